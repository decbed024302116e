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
          registry: {type: string, minLength: 1, description: CSV registry of file ids, names and md5 sums for a private link., default: data/figshare_registry.csv}
          retries: {type: integer, minimum: 1, maximum: 20, description: Attempts per request., default: 4}
          backoff_s: {type: number, minimum: 0, maximum: 600, description: First backoff delay in seconds., default: 1.0}
          timeout_s: {type: number, exclusiveMinimum: 0, maximum: 3600, description: Request timeout in seconds., default: 60}
          page_size: {type: integer, minimum: 1, maximum: 1000, description: Files per page of the API listing., default: 100}
          adapter: {type: string, enum: [drama2020], description: Adapter converting the download into a contract folder., default: drama2020}
          doi: {type: [string, "null"], pattern: "^(doi:|https?://(dx\\.)?doi\\.org/)?10\\.[0-9]{4,9}/\\S+$", description: "DOI of the published figshare article (e.g. 10.6084/m9.figshare.<id>.v<n>); used when article_id is null, before private_link.", default: null}
          deadline_s: {type: number, exclusiveMinimum: 0, maximum: 86400, description: "Seconds one file may take over all its attempts, and one API page (a slow drip fails after this).", default: 1800}
          size_slack_bytes: {type: integer, minimum: 0, maximum: 16777216, description: "Bytes a body may exceed its listed size by before the transfer is stopped (nothing beyond is written).", default: 65536}
          max_listing_bytes: {type: integer, minimum: 65536, maximum: 1073741824, description: "Largest API answer read (one listing page, one article record, a saved listing), in bytes.", default: 16777216}
          max_member_bytes: {type: integer, minimum: 1024, maximum: 68719476736, description: "Largest uncompressed size of one zip member (bytes), checked before extraction.", default: 1073741824}
          max_compression_ratio: {type: number, minimum: 1, maximum: 100000, description: "Largest uncompressed/compressed size ratio of a zip member above 1 MiB, checked before extraction.", default: 200}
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
      plate_noise_n: {type: number, minimum: 0, maximum: 100, description: S.d. of white noise on each force channel (N)., default: 2.0}
      plate_moment_noise_nm: {type: number, minimum: 0, maximum: 50, description: S.d. of white noise on each moment channel (N m)., default: 0.2}
      marker_noise_m: {type: number, minimum: 0, maximum: 0.01, description: S.d. of marker jitter with zero Winter-weighted mean (m)., default: 0.0002}
      r2_90_target: {type: number, minimum: 0.5, maximum: 1, description: "Target R^2 of the noise-free 90 % lines that sets the GRF-direction scatter (1 = no scatter).", default: 0.90}
      impact_peak_bw: {type: number, minimum: 0, maximum: 5, description: Peak of the impact transient (BW)., default: 0.8}
      trial_vp_sd_m: {type: number, minimum: 0, maximum: 0.1, description: Trial-to-trial s.d. of the model VP about the subject VP (m)., default: 0.008}
      grf_convention: {enum: [reaction, action], description: "What the plate channels store: the reaction on the subject (real exports) or the load on the plate.", default: reaction}
  preprocess:
    type: object
    additionalProperties: false
    properties:
      filter_order: {type: integer, minimum: 1, maximum: 8, description: Butterworth order of one pass., default: 4}
      marker_cutoff_hz: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 125, description: Marker low-pass cut-off (Hz) below the 125 Hz Nyquist frequency., default: 12.0}
      force_cutoff_hz: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 500, description: Force and CoP low-pass cut-off (Hz) below the 500 Hz Nyquist frequency., default: 300.0}
      stance_threshold_n: {type: number, exclusiveMinimum: 0, maximum: 500, description: Vertical GRF threshold for stance (N)., default: 20.0}
      max_gap_frames: {type: integer, minimum: 0, maximum: 250, description: Longest marker gap that is filled (frames)., default: 10}
      min_contact_s: {type: number, minimum: 0, maximum: 0.5, description: Shortest run above threshold that counts as a contact (s)., default: 0.03}
      saturation_run_samples: {type: integer, minimum: 2, maximum: 1000, description: Identical consecutive extreme samples that count as saturation., default: 5}
      grf_sign:
        enum: [auto, reaction, action]
        default: auto
        description: "How the sign of each plate's force is decided: auto (per plate and trial, from the data), reaction (the file stores the reaction on the subject), action (the load on the plate)."
      plausibility:
        type: object
        additionalProperties: false
        default: {}
        description: Thresholds of the plausibility checks of each trial (src/vprun/experiment/plausibility.py).
        properties:
          c7_height_ratio_min: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.6, description: Smallest median C7 height above the feet / subject height.}
          c7_height_ratio_max: {type: number, exclusiveMinimum: 0, maximum: 2, default: 1.0, description: Largest median C7 height above the feet / subject height.}
          min_running_speed_m_per_s: {type: number, minimum: 0, maximum: 10, default: 2.0, description: Smallest mean horizontal CoM speed of a running trial (m/s).}
          max_stance_s: {type: number, exclusiveMinimum: 0, maximum: 5, default: 0.45, description: Longest contact on one plate for running (s).}
          cop_load_n: {type: number, exclusiveMinimum: 0, maximum: 2000, default: 50.0, description: Vertical load above which the CoP is checked (N).}
          cop_outside_margin_m: {type: number, minimum: 0, maximum: 1, default: 0.02, description: How far a loaded CoP may lie outside the plate outline (m).}
          cop_outside_max_fraction: {type: number, minimum: 0, maximum: 1, default: 0.05, description: Largest fraction of the loaded samples whose CoP may lie beyond that margin.}
          grf_line_foot_max_m: {type: number, exclusiveMinimum: 0, maximum: 2, default: 0.10, description: Largest median sagittal distance between the GRF line and the stance foot (m).}
          step_down_m: {type: number, minimum: 0, maximum: 1, default: 0.10, description: Height by which plate 2 is lowered for V10, C10 and C0 (m).}
          surface_height_tolerance_m: {type: number, exclusiveMinimum: 0, maximum: 0.5, default: 0.02, description: Allowed deviation of plate 2's surface from the height its condition implies (m).}
          dead_moment_rel_residual: {type: number, minimum: 0, maximum: 0.01, default: 1.0e-9, description: "A moment channel is dead when the CoP (or free moment) it gives is an affine function of the forces, to this relative residual."}
          grf_pivot_min_spread_m: {type: number, minimum: 0, maximum: 0.1, default: 0.0005, description: "Smallest median distance of a plate's lab-frame GRF lines from their common point (m); moments in the wrong unit make it ~0."}
          cutoff_above_nyquist: {enum: [lower, exclude], default: lower, description: "A cut-off at or above the Nyquist frequency of a file: lower it (recorded) or exclude the trial."}
          nyquist_fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.8, description: Fraction of the Nyquist frequency a too-high cut-off is lowered to.}
  lab:
    type: object
    additionalProperties: false
    description: The lab that recorded the C3D files (docs/data-contract.md).
    default: {profile: contract, plates: auto, plate_level_tolerance_m: 0.005}
    properties:
      profile: {type: string, minLength: 1, description: Lab profile name under config/labs/ or path of a profile YAML file., default: contract}
      plates:
        description: Plates of step -1 and step 0, auto or two 1-based plate numbers.
        default: auto
        oneOf:
          - {const: auto}
          - {type: array, items: {type: integer, minimum: 1}, minItems: 2, maxItems: 2, uniqueItems: true}
      plate_level_tolerance_m: {type: number, minimum: 0, maximum: 0.1, description: Largest height difference between a plate's corners (m)., default: 0.005}
  analysis:
    type: object
    additionalProperties: false
    properties:
      n_normalised: {type: integer, minimum: 11, maximum: 1001, description: Samples per normalised stance., default: 101}
      r2_instants: {type: integer, minimum: 10, maximum: 1000, description: Stance instants per trial in R^2., default: 100}
      drop_fraction: {type: number, minimum: 0, exclusiveMaximum: 0.5, description: Fraction of stance dropped for the 90 % fit window., default: 0.1}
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
          mass_kg: {type: number, exclusiveMinimum: 0, maximum: 500, description: Body mass (kg)., default: 80.0}
          inertia_kgm2: {type: number, exclusiveMinimum: 0, maximum: 100, description: Trunk inertia (kg m^2)., default: 5.0}
          stiffness_n_per_m: {type: number, exclusiveMinimum: 0, maximum: 1.0e+6, description: Leg stiffness (N/m)., default: 18000.0}
          damping_n_s_per_m2: {type: number, minimum: 0, maximum: 1.0e+5, description: Bilinear damping coefficient (N s/m^2)., default: 680.0}
          leg_length_m: {type: number, exclusiveMinimum: 0, maximum: 3, description: Leg rest length (m)., default: 1.0}
          hip_to_com_m: {type: number, minimum: 0, maximum: 1, description: Hip-CoM distance (m)., default: 0.1}
          gravity_m_per_s2: {type: number, exclusiveMinimum: 0, maximum: 30, description: Gravity (m/s^2)., default: 9.81}
      base_gait:
        type: object
        additionalProperties: false
        properties:
          speed_m_per_s: {type: number, exclusiveMinimum: 0, maximum: 15, description: Apex forward speed (m/s)., default: 5.0}
          r_vp_m: {type: number, minimum: 0, maximum: 2, description: VP radius (m)., default: 0.3}
          theta_vp_deg: {type: number, minimum: -360, maximum: 360, description: VP angle (deg)., default: -180.0}
          trunk_excursion_deg: {type: number, exclusiveMinimum: 0, maximum: 45, description: Trunk excursion in stance (deg)., default: 4.45}
          tune: {enum: [leg_angle, damping], description: "Quantity the base-gait search adjusts besides the apex state.", default: leg_angle}
          leg_angle_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 180, description: Leg angle at touch-down for tune damping (deg)., default: 66.0}
      controller:
        type: object
        additionalProperties: false
        properties:
          k_vp: {type: number, minimum: 0, maximum: 10, description: "VP-angle gain (0 holds the VP angle fixed; a negative gain drives the trunk away from its target).", default: 0.0}
          trunk_measure: {enum: [mean_angle_last_step, apex_angle_change, apex_angle, mean_angle_change], description: Trunk measure in the VP law., default: apex_angle_change}
          speed_reference: {enum: [fixed, previous_apex, energy_equivalent], description: Desired-speed update of the leg-angle law., default: fixed}
          k_xdot_at_10cm: {type: number, minimum: 0, maximum: 2, default: 0.25, description: Leg-angle gain at -0.10 m.}
          k_xdot0_ratio_at_10cm: {type: number, minimum: 0, maximum: 2, default: 0.0, description: k_xdot0 / k_xdot at -0.10 m.}
          k_xdot_at_40cm: {type: number, minimum: 0, maximum: 2, default: 0.2, description: Leg-angle gain at -0.40 m.}
          k_xdot0_ratio_at_40cm: {type: number, minimum: 0, maximum: 2, default: 0.0, description: k_xdot0 / k_xdot at -0.40 m.}
      terrain:
        type: object
        additionalProperties: false
        default: {step_up_clearance_m: 0.001, pothole_dz_m: -0.10, pothole_steps: 1}
        properties:
          step_up_clearance_m: {type: number, exclusiveMinimum: 0, maximum: 0.2, description: Foot height above a higher ground at apex kept by the step-up leg placement (m)., default: 0.001}
          pothole_dz_m: {type: number, minimum: -0.6, exclusiveMaximum: 0, description: Depth of the simulated pothole (m)., default: -0.10}
          pothole_steps: {type: integer, minimum: 1, maximum: 100, description: Steps in the pothole before the ground is back at 0., default: 1}
      stepdown:
        type: object
        additionalProperties: false
        properties:
          dz_m:
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: number, minimum: -0.6, maximum: 0.3}
            description: Terrain step heights at step 0 (m; negative down, positive a step-up).
          n_steps: {type: integer, minimum: 2, maximum: 1000, description: Steps per gait., default: 100}
          recovery_tol: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: Dimensionless apex distance counted as recovered., default: 0.01}
      solver:
        type: object
        additionalProperties: false
        properties:
          rtol: {type: number, exclusiveMinimum: 0, maximum: 0.001, description: Relative tolerance., default: 1.0e-12}
          atol: {type: number, exclusiveMinimum: 0, maximum: 0.001, description: Absolute tolerance., default: 1.0e-12}
          engine: {enum: [fast, reference], description: Stance integrator (numba DOP853 or scipy solve_ivp)., default: fast}
      falls:
        type: object
        additionalProperties: false
        properties:
          min_com_height_m: {type: number, exclusiveMinimum: 0, maximum: 2, description: Lowest CoM height above ground before a fall (m)., default: 0.5}
          max_trunk_angle_deg: {type: number, exclusiveMinimum: 0, maximum: 180, description: Largest trunk angle before a fall (deg)., default: 60.0}
          max_stance_time_s: {type: number, exclusiveMinimum: 0, maximum: 10, description: Longest stance before no-take-off (s)., default: 1.0}
      n_normalised: {type: integer, minimum: 11, maximum: 1001, description: Samples per stored stance., default: 101}
      k_vp_scan:
        type: object
        additionalProperties: false
        properties:
          k_vp: {type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: 0, maximum: 10}, description: VP gains scanned.}
          trunk_measures: {type: array, minItems: 1, uniqueItems: true, items: {enum: [mean_angle_last_step, apex_angle_change, apex_angle, mean_angle_change]}, description: Readings of dtheta_C scanned.}
          within_steps: {type: integer, minimum: 1, maximum: 1000, description: Recovery within this many steps counts as the paper's claim., default: 20}
          speed_references: {type: array, minItems: 1, uniqueItems: true, items: {enum: [fixed, previous_apex, energy_equivalent]}, description: Desired-speed updates scanned., default: [fixed]}
          k_xdot_at_10cm: {type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: 0, maximum: 2}, description: Leg-angle gains at -10 cm scanned (s/m)., default: [0.25]}
          k_xdot0_ratio_at_10cm: {type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: 0, maximum: 2}, description: k_xdot0/k_xdot at -10 cm scanned., default: [0.5]}
      max_drop:
        type: object
        additionalProperties: false
        default: {lowest_m: -0.60, resolution_m: 0.01, n_steps: 100}
        properties:
          lowest_m: {type: number, minimum: -2, exclusiveMaximum: 0, description: Deepest drop of the bisection (m)., default: -0.60}
          resolution_m: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: Bisection resolution (m)., default: 0.01}
          n_steps: {type: integer, minimum: 2, maximum: 1000, description: Steps within which the drop must be recovered., default: 100}
      claims:
        type: object
        additionalProperties: false
        default: {dz_m: -0.10, within_steps: 15, max_step1_residual: 0.10}
        properties:
          dz_m: {type: number, minimum: -0.6, exclusiveMaximum: 0, description: Drop whose step-1 numbers are compared with the paper's (m)., default: -0.10}
          within_steps: {type: integer, minimum: 1, maximum: 1000, description: Recovery within this many steps counts for the claim., default: 15}
          max_step1_residual: {type: number, exclusiveMinimum: 0, maximum: 10, description: Largest relative error of the step-1 numbers that counts as a fit., default: 0.10}
      floquet:
        type: object
        additionalProperties: false
        default: {fd_step: 1.0e-5, gain_dz_m: -0.10}
        properties:
          fd_step: {type: number, exclusiveMinimum: 0, maximum: 0.01, description: Central finite-difference step on the dimensionless state., default: 1.0e-5}
          gain_dz_m: {type: number, minimum: -0.6, maximum: 0.3, description: Drop whose scheduled leg gains the closed loop uses (m)., default: -0.10}
      stability_map:
        type: object
        additionalProperties: false
        properties:
          dz_m: {type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: -0.6, maximum: 0.3}, description: Drop heights of the maps (m).}
          r_vp_m: {type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: 0, maximum: 2}, description: VP radii (m).}
          k_xdot0_share: {type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: 0, maximum: 2}, description: k_xdot0/k_xdot values.}
          k_vp: {type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: 0, maximum: 10}, description: VP gains.}
          k_xdot: {type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: 0, maximum: 2}, description: Leg-angle gains (s/m).}
          kvp_kxdot_dz_m: {type: number, minimum: -0.6, maximum: 0.3, description: Drop of the k_vp x k_xdot map (m)., default: -0.30}
          n_steps: {type: integer, minimum: 2, maximum: 1000, description: Steps per gait., default: 100}
          parts: {type: integer, minimum: 1, maximum: 1000, description: Jobs per map., default: 2}
      sweep:
        type: object
        additionalProperties: false
        properties:
          dz_m: {type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: -0.6, maximum: 0}, description: Swept drop heights (m).}
          r_vp_m: {type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: 0, maximum: 2}, description: Swept VP radii (m).}
          theta_vp_offset_deg: {type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: -90, maximum: 90}, description: Offsets of the VP angle from step 0 on the -180 deg base gait (deg)., default: [0.0]}
          speed_m_per_s: {type: array, minItems: 1, uniqueItems: true, items: {type: number, exclusiveMinimum: 0, maximum: 15}, description: Swept speeds (m/s).}
          k_vp: {type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: 0, maximum: 10}, description: Swept VP gains.}
          trunk_measure: {type: array, minItems: 1, uniqueItems: true, items: {enum: [mean_angle_last_step, apex_angle_change, apex_angle, mean_angle_change]}, description: Swept readings of dtheta_C., default: [apex_angle_change]}
          speed_reference: {type: array, minItems: 1, uniqueItems: true, items: {enum: [fixed, previous_apex, energy_equivalent]}, description: Swept desired-speed updates., default: [fixed]}
          k_xdot_at_10cm: {type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: 0, maximum: 2}, description: Swept leg gains at -10 cm (s/m)., default: [0.25]}
          k_xdot0_ratio_at_10cm: {type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: 0, maximum: 2}, description: Swept k_xdot0/k_xdot at -10 cm., default: [0.5]}
          chunk_size: {type: integer, minimum: 1, maximum: 100000, description: Grid points per job., default: 50}
          chunk_axes:
            type: array
            minItems: 1
            uniqueItems: true
            items: {enum: [dz_m, r_vp_m, theta_vp_offset_deg, speed_m_per_s, k_vp, trunk_measure, speed_reference, k_xdot_at_10cm, k_xdot0_ratio_at_10cm]}
            description: Sweep axes a chunk may span (its points share every other axis).
            default: [dz_m]
  compare:
    type: object
    additionalProperties: false
    description: Experiment vs. model comparison (figures results/figures/compare_*, table results/tables/exp_vs_model).
    default: {dz_m: -0.10}
    properties:
      dz_m: {type: number, minimum: -0.6, exclusiveMaximum: 0, description: "Simulated step-down height compared with the experiment's 10 cm drop (m); must be one of simulation.stepdown.dz_m.", default: -0.10}
