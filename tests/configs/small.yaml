# Small configuration for fast tests; merged over config/config.yaml.
synthetic:
  scale: small
# Simulation: shorter gaits and a small scan/sweep (the default config runs the paper set).
simulation:
  stepdown:
    n_steps: 20
  k_vp_scan:
    k_vp: [0.0, 0.125]
    trunk_measures: [apex_angle_change]
    within_steps: 20
  sweep:
    dz_m: [-0.10, -0.40]
    r_vp_m: [0.30]
    theta_vp_deg: [-180.0]
    speed_m_per_s: [5.0]
    k_vp: [0.125]
    chunk_size: 50
