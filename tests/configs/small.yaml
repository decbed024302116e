# Small configuration for fast tests; merged over config/config.yaml.
synthetic:
  scale: small
