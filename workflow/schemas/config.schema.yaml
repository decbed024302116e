$schema: "https://json-schema.org/draft/2020-12/schema"
description: Configuration of the vprun workflow (config/config.yaml).
type: object
additionalProperties: false
required: [data, synthetic, preprocess, analysis, stats, simulation]
$defs:
  positive: {type: number, exclusiveMinimum: 0}
properties:
  data:
    type: object
    additionalProperties: false
    required: [source]
    properties:
      source:
        description: Where trial data come from.
        enum: [synthetic, figshare, local]
        default: synthetic
      local_path:
        description: Contract dataset folder, required for source local.
        type: [string, "null"]
        default: null
      figshare:
        type: object
        additionalProperties: false
        properties:
          api_url: {type: string, pattern: "^https?://", description: Base URL of the figshare API v2., default: "https://api.figshare.com/v2"}
          download_url: {type: string, pattern: "^https?://", description: Base URL of figshare's file downloads., default: "https://figshare.com/ndownloader/files"}
          article_id: {type: [integer, "null"], minimum: 1, description: Public figshare article id., default: null}
          private_link: {type: [string, "null"], pattern: "^[0-9a-f]+$", description: Token of a private share link., default: null}
          registry: {type: string, description: CSV registry of file ids, names and md5 sums for a private link.}
          retries: {type: integer, minimum: 1, maximum: 20, description: Attempts per request., default: 4}
          backoff_s: {type: number, minimum: 0, maximum: 600, description: First backoff delay in seconds., default: 1.0}
          timeout_s: {type: number, exclusiveMinimum: 0, maximum: 3600, description: Request timeout in seconds., default: 60}
          adapter: {type: string, enum: [drama2020], description: Adapter converting the download into a contract folder., default: drama2020}
    if:
      properties: {source: {const: local}}
    then:
      required: [local_path]
      properties:
        local_path: {type: string, minLength: 1}
  synthetic:
    type: object
    additionalProperties: false
    required: [seed, scale]
    properties:
      seed: {type: integer, minimum: 0, description: Seed of the generator., default: 20200527}
      scale: {enum: [paper, small], description: "paper: 10 subjects x 50 trials; small: a fast subset.", default: paper}
      plate_noise_n: {type: number, minimum: 0, maximum: 100, description: S.d. of plate channel noise (N)., default: 2.0}
      marker_noise_m: {type: number, minimum: 0, maximum: 0.01, description: S.d. of marker noise (m)., default: 0.0002}
      grf_angle_scatter_rad: {type: number, minimum: 0, maximum: 0.5, description: S.d. of GRF direction scatter (rad)., default: 0.035}
      impact_peak_bw: {type: number, minimum: 0, maximum: 5, description: Peak of the impact transient (BW)., default: 0.8}
  preprocess:
    type: object
    additionalProperties: false
    properties:
      filter_order: {type: integer, minimum: 1, maximum: 8, description: Butterworth order of one pass., default: 4}
      marker_cutoff_hz: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 125, description: Marker low-pass cut-off (Hz) below the 125 Hz Nyquist frequency., default: 12.0}
      force_cutoff_hz: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 500, description: Force low-pass cut-off (Hz) below the 500 Hz Nyquist frequency., default: 50.0}
      stance_threshold_n: {type: number, exclusiveMinimum: 0, maximum: 500, description: Vertical GRF threshold for stance (N)., default: 20.0}
      max_gap_frames: {type: integer, minimum: 0, maximum: 250, description: Longest marker gap that is filled (frames)., default: 10}
  analysis:
    type: object
    additionalProperties: false
    properties:
      n_normalised: {type: integer, minimum: 11, maximum: 1001, description: Samples per normalised stance., default: 101}
      r2_instants: {type: integer, minimum: 10, maximum: 1000, description: Stance instants per trial in R^2., default: 100}
      drop_fraction: {type: number, minimum: 0, exclusiveMaximum: 0.5, description: Fraction of stance dropped for the 90 % dataset., default: 0.1}
      stats_conditions:
        type: array
        minItems: 2
        uniqueItems: true
        items: {enum: [V0, V10, C10]}
        description: Conditions in the statistics (C0 has no VP).
        default: [V0, V10, C10]
  stats:
    type: object
    additionalProperties: false
    properties:
      alpha: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: Significance level., default: 0.05}
  simulation:
    type: object
    additionalProperties: false
    properties:
      model:
        type: object
        additionalProperties: false
        properties:
          mass_kg: {$ref: "#/$defs/positive", description: Body mass (kg)., default: 80.0}
          inertia_kgm2: {$ref: "#/$defs/positive", description: Trunk inertia (kg m^2)., default: 5.0}
          stiffness_n_per_m: {$ref: "#/$defs/positive", description: Leg stiffness (N/m)., default: 18000.0}
          damping_n_s_per_m2: {type: number, minimum: 0, description: Bilinear damping coefficient (N s/m^2)., default: 680.0}
          leg_length_m: {$ref: "#/$defs/positive", description: Leg rest length (m)., default: 1.0}
          hip_to_com_m: {type: number, minimum: 0, maximum: 1, description: Hip-CoM distance (m)., default: 0.1}
          gravity_m_per_s2: {$ref: "#/$defs/positive", description: Gravity (m/s^2)., default: 9.81}
      base_gait:
        type: object
        additionalProperties: false
        properties:
          speed_m_per_s: {type: number, exclusiveMinimum: 0, maximum: 15, description: Apex forward speed (m/s)., default: 5.0}
          r_vp_m: {type: number, minimum: 0, maximum: 2, description: VP radius (m)., default: 0.3}
          theta_vp_deg: {type: number, minimum: -360, maximum: 360, description: VP angle (deg)., default: -180.0}
          trunk_excursion_deg: {type: number, exclusiveMinimum: 0, maximum: 45, description: Trunk excursion in stance (deg)., default: 4.45}
      controller:
        type: object
        additionalProperties: false
        properties:
          k_vp: {type: number, minimum: 0, maximum: 10, description: VP-angle gain., default: 0.5}
          trunk_measure: {enum: [mean_angle_last_step, apex_angle_change, apex_angle], description: Trunk measure in the VP law., default: mean_angle_last_step}
          k_xdot_at_10cm: {type: number, minimum: 0, maximum: 2, default: 0.25, description: Leg-angle gain at -0.10 m.}
          k_xdot0_ratio_at_10cm: {type: number, minimum: 0, maximum: 2, default: 0.5, description: k_xdot0 / k_xdot at -0.10 m.}
          k_xdot_at_40cm: {type: number, minimum: 0, maximum: 2, default: 0.2, description: Leg-angle gain at -0.40 m.}
          k_xdot0_ratio_at_40cm: {type: number, minimum: 0, maximum: 2, default: 0.3, description: k_xdot0 / k_xdot at -0.40 m.}
      stepdown:
        type: object
        additionalProperties: false
        properties:
          dz_m:
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: number, minimum: -0.6, maximum: 0}
            description: Step-down heights (m).
          n_steps: {type: integer, minimum: 2, maximum: 1000, description: Steps per gait., default: 100}
          recovery_rtol: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: Recovery tolerance., default: 0.01}
      solver:
        type: object
        additionalProperties: false
        properties:
          rtol: {type: number, exclusiveMinimum: 0, maximum: 0.001, description: Relative tolerance., default: 1.0e-12}
          atol: {type: number, exclusiveMinimum: 0, maximum: 0.001, description: Absolute tolerance., default: 1.0e-12}
      n_normalised: {type: integer, minimum: 11, maximum: 1001, description: Samples per stored stance., default: 101}
      k_vp_scan:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, minimum: 0, maximum: 10}
        description: k_vp values scanned.
      sweep:
        type: object
        additionalProperties: false
        properties:
          dz_m: {type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: -0.6, maximum: 0}, description: Swept drop heights (m).}
          r_vp_m: {type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: 0, maximum: 2}, description: Swept VP radii (m).}
          theta_vp_deg: {type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: -360, maximum: 360}, description: Swept VP angles (deg).}
          speed_m_per_s: {type: array, minItems: 1, uniqueItems: true, items: {type: number, exclusiveMinimum: 0, maximum: 15}, description: Swept speeds (m/s).}
          k_vp: {type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: 0, maximum: 10}, description: Swept VP gains.}
          chunk_size: {type: integer, minimum: 1, maximum: 100000, description: Grid points per job., default: 50}
