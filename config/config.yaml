# vprun default configuration.
# Every key is validated at start against workflow/schemas/config.schema.yaml;
# see config/README.md for what each key does and how to change one key only
# (snakemake -c2 --configfile my-changes.yaml merges your file over this one).

# ---------------------------------------------------------------------------
# Where the trial data come from.
data:
  # synthetic: generate the embedded physics-based dataset (works offline);
  # figshare: download the paper's data from figshare (needs internet);
  # local: use a dataset folder in the data-contract layout (docs/data-contract.md) at data.local_path.
  source: synthetic
  # Folder of a contract dataset (subjects.csv, trials.csv, *.c3d); only for source: local.
  local_path: null
  figshare:
    # Base URL of the figshare REST API v2 (tests point it at a local server).
    api_url: https://api.figshare.com/v2
    # Base URL of figshare's file download service.
    download_url: https://figshare.com/ndownloader/files
    # Public article id; when null, the private share link below is used with the registry file.
    article_id: null
    # Token of the private share link from the paper's data statement (figshare.com/s/<token>).
    private_link: f52bb001615718f5de80
    # CSV registry (columns id, name, md5, size) used for a private link, where the API cannot list files.
    registry: data/figshare_registry.csv
    # Number of attempts per HTTP request before giving up (exponential backoff between them).
    retries: 4
    # First backoff delay in seconds; doubles after each failed attempt.
    backoff_s: 1.0
    # Seconds to wait for a server answer before a request counts as failed.
    timeout_s: 60
    # Files per page when listing a public article through the API (figshare allows up to 1000).
    page_size: 100
    # Name of the adapter that converts the downloaded files into a contract folder.
    adapter: drama2020
    # DOI of the published article (10.6084/m9.figshare.<id>[.v<n>]); used when article_id is null,
    # before private_link. A versioned DOI downloads exactly that version.
    doi: null
    # Seconds one file may take over all its attempts (and one API page); a 1 byte/s drip fails after this.
    deadline_s: 1800
    # Bytes a download may exceed its listed size by before it is stopped (nothing beyond is written).
    size_slack_bytes: 65536
    # Largest API answer read (one listing page or article record, or a saved listing), in bytes.
    max_listing_bytes: 16777216
    # Largest uncompressed size of one zip member (bytes), checked before anything is extracted.
    max_member_bytes: 1073741824
    # Largest uncompressed/compressed ratio of a zip member above 1 MiB (zip-bomb guard).
    max_compression_ratio: 200

# ---------------------------------------------------------------------------
# The embedded synthetic dataset (used when data.source is synthetic).
synthetic:
  # Seed of the random generator: the same seed gives byte-identical files.
  seed: 20200527
  # paper: 10 subjects x (V0 15, V10 15, C0 12, C10 8) trials; small: a fast subset for tests.
  scale: paper
  # Standard deviation of white noise on each force channel Fx..Fz of both plates (N).
  plate_noise_n: 2.0
  # Standard deviation of white noise on each moment channel Mx..Mz of both plates (N*m; stored in N*mm).
  plate_moment_noise_nm: 0.2
  # Standard deviation of marker jitter (m); the jitter leaves the Winter CoM of the markers unchanged.
  marker_noise_m: 0.0002
  # Target R^2 of the 90 % fit window that sets the GRF-direction scatter (each subject draws a value within
  # +-0.02 of it); the R^2 of docs/data-contract.md §6 of the noise-free lines comes out ~0.01-0.03 lower. 1.0 = no scatter.
  r2_90_target: 0.90
  # Peak of the impact transient in the first 5 % of stance (body weights); 0 = no impact.
  impact_peak_bw: 0.8
  # Trial-to-trial s.d. of the model VP about the subject's VP (m), each coordinate.
  trial_vp_sd_m: 0.008
  # What the plate channels store (docs/data-contract.md §5): reaction = the reaction on the subject in plate
  # coordinates, as real exports do (raw Fz of the z-down plate negative in stance); action = the load on the
  # plate (the opposite sign, as some systems store it). Both must give the same results (preprocess.grf_sign).
  grf_convention: reaction

# ---------------------------------------------------------------------------
# Preprocessing of each trial (experimental half).
preprocess:
  # Zero-lag Butterworth low-pass (filtfilt): order of the single pass; the
  # forward-backward filter doubles it. 4th order is the usual gait-lab choice.
  filter_order: 4
  # Marker cut-off (Hz). ~10-15 Hz keeps running kinematics (Winter 2009) and removes marker jitter.
  marker_cutoff_hz: 12.0
  # Force (and CoP) cut-off (Hz). The touch-down impact transient carries content up to ~200 Hz, and it
  # is what the 100 % fit window shows (the paper's R^2 of the 100 % fit window is below that of the 90 %);
  # forces are not differentiated, so the filter only needs to remove plate noise near the 500 Hz
  # Nyquist frequency. 50 Hz, common for gait kinetics, smears the impact into the 90 % window.
  force_cutoff_hz: 300.0
  # Stance = longest run of samples with vertical GRF on the subject above this threshold (N).
  stance_threshold_n: 20.0
  # Longest marker gap (point frames) that is filled by cubic interpolation; a longer gap excludes the trial.
  max_gap_frames: 10
  # Shortest run above the threshold that counts as a contact (s); a second such run on one plate
  # (both feet on the plate) excludes the trial. Shorter runs are noise spikes.
  min_contact_s: 0.03
  # Identical consecutive samples at a force channel's extreme value that count as amplifier saturation.
  saturation_run_samples: 5
  # Sign of each plate's force (docs/data-contract.md §5). auto: per plate and trial, the sign that makes the
  # large vertical load of a contact positive (recorded as grf_sign in the NetCDF and grf_sign_plate1/2 in
  # results/exp/stances.csv); reaction: the file stores the reaction on the subject (Vicon, QTM, Motion
  # Analysis: ezc3d's lab-frame Fz > 0 in stance); action: it stores the load on the plate (e.g. Peak).
  # A forced mode that the data contradict excludes the trial, saying so.
  grf_sign: auto
  # Plausibility checks of each trial; a failing check is an exclusion in results/exp/excluded_trials.csv
  # whose reason names the key below.
  plausibility:
    # Median C7 height above the lowest foot marker / height_m of subjects.csv; outside this range the markers
    # are not in the unit POINT:UNITS says (a factor 10 or 1000 off).
    c7_height_ratio_min: 0.6
    c7_height_ratio_max: 1.0
    # Mean horizontal CoM speed (m/s) below which a trial is not running over the plates (treadmill, walking,
    # standing). A runner going in -X is turned 180 degrees about the vertical into the contract frame and
    # recorded (mirrored).
    min_running_speed_m_per_s: 2.0
    # Longest contact on one plate (s) for running; longer is walking.
    max_stance_s: 0.45
    # The CoP checks use samples with more vertical load than this (N).
    cop_load_n: 50.0
    # A loaded CoP more than this outside the plate outline (m) excludes the trial: CORNERS rotated relative to
    # the data, or moments in the wrong unit.
    cop_outside_margin_m: 0.02
    # ... for more than this fraction of the loaded samples (real plates put a few low-load touch-down samples
    # outside: 7 of a contact in the c3d.org type-2a sample, all below 160 N).
    cop_outside_max_fraction: 0.05
    # Largest median sagittal distance (m) between the GRF line and the stance foot (LMAL-TOE5).
    grf_line_foot_max_m: 0.10
    # Plate 2's surface relative to plate 1: level for V0, lowered by step_down_m (m) for V10, C10 and C0 (C0's
    # block makes the step level, but the plate itself is lowered), within surface_height_tolerance_m (m).
    step_down_m: 0.10
    surface_height_tolerance_m: 0.02
    # A moment channel whose CoP (or free moment) is an affine function of the forces to this relative residual
    # is dead (constant).
    dead_moment_rel_residual: 1.0e-9
    # Moments in the wrong unit (N*m labelled N*mm): every GRF line of the plate then passes through the transducer
    # origin. The median distance (m) of the lab-frame lines from their common point must be at least this
    # (below 0.05 mm with moments 1000 x too small; 3.3-7.7 mm on the synthetic trials).
    grf_pivot_min_spread_m: 0.0005
    # A cut-off at or above the Nyquist frequency of a file (e.g. 300 Hz on 500 Hz analog data): lower it to
    # nyquist_fraction x Nyquist and record it (lower), or exclude the trial (exclude).
    cutoff_above_nyquist: lower
    nyquist_fraction: 0.8

# ---------------------------------------------------------------------------
# The lab that recorded the C3D files (docs/data-contract.md, "Landmarks and lab profiles").
lab:
  # Lab profile: a name under config/labs/ (contract, plug-in-gait) or the path of a profile YAML file.
  # It maps the lab's marker labels onto the contract's 12 landmarks and says which file axes are
  # forward and up; `python -m vprun c3d --profile NAME FILE...` shows what it makes of a file.
  profile: contract
  # Which plates carry step -1 and step 0: auto (the two plates in the order the runner loads them)
  # or two 1-based plate numbers of the C3D file, e.g. [2, 3].
  plates: auto
  # Largest height difference between a plate's four CORNERS that is accepted (m; surveyed plates
  # differ by 1-2 mm); within it the surface height is their mean, beyond it the file is refused.
  plate_level_tolerance_m: 0.005

# ---------------------------------------------------------------------------
# Per-stance analysis (experimental half).
analysis:
  # Samples of the stance-normalised time series (0 ... 100 % of stance).
  n_normalised: 101
  # Stance instants per trial in the R^2 sums (the paper's N_% = 100).
  r2_instants: 100
  # Fraction of stance dropped at the start for the 90 % fit window.
  drop_fraction: 0.10
  # Conditions that enter the statistics (C0 is read and counted but has no VP).
  stats_conditions: [V0, V10, C10]

# ---------------------------------------------------------------------------
# Statistics (Table 1).
stats:
  # Significance level for post hoc superscripts and bold p-values.
  alpha: 0.05

# ---------------------------------------------------------------------------
# TSLIP simulation (paper Table A1 and section 2.2).
simulation:
  model:
    # Body mass (kg).
    mass_kg: 80.0
    # Trunk moment of inertia about the CoM (kg m^2).
    inertia_kgm2: 5.0
    # Leg spring stiffness (N/m).
    stiffness_n_per_m: 18000.0
    # Bilinear damper coefficient c in F_dp = c * ldot * (l - l0) (N s / m^2); see config/README.md.
    damping_n_s_per_m2: 680.0
    # Leg rest length (m).
    leg_length_m: 1.0
    # Distance hip - CoM along the trunk axis, hip below the CoM (m).
    hip_to_com_m: 0.1
    # Gravitational acceleration (m/s^2).
    gravity_m_per_s2: 9.81
  base_gait:
    # Forward speed at apex of the periodic gait (m/s).
    speed_m_per_s: 5.0
    # Distance from the CoM to the virtual point (m).
    r_vp_m: 0.30
    # VP angle in the CoM-centred, gravity-aligned frame (deg); -180 is straight below the CoM.
    theta_vp_deg: -180.0
    # Trunk angular excursion during stance that picks one gait out of the periodic family (deg).
    trunk_excursion_deg: 4.45
    # What the base-gait search adjusts besides apex height, trunk angle and rate:
    # leg_angle (damping fixed above; the leg angle comes out, 66.1 deg) or damping
    # (leg angle fixed at leg_angle_deg, c comes out).
    tune: leg_angle
    # Leg angle at touch-down (deg), used only with tune: damping.
    leg_angle_deg: 66.0
  controller:
    # Gain of the VP-angle law theta_VP,i = theta_VP,i-1 + k_vp (theta_C_des - dtheta_C) (-);
    # 0 holds the VP angle at -180 deg. The default controller (k_vp 0, k_xdot0 ratios 0) is the
    # controller scan's robust choice (results/sim/kvp_scan.nc, attrs chosen_*): the largest
    # recoverable drop, then the fastest convergence; see config/README.md.
    k_vp: 0.0
    # Which trunk measure enters the VP law (dtheta_C): mean_angle_last_step, apex_angle,
    # apex_angle_change or mean_angle_change; see config/README.md.
    trunk_measure: apex_angle_change
    # Desired-speed update of the leg-angle law (the paper's "update the desired forward speed"):
    # fixed (the base speed), previous_apex (the last apex speed) or energy_equivalent (the speed
    # that holds the current excess energy as kinetic energy); see config/README.md.
    speed_reference: fixed
    # Leg-angle gains (k_xdot, k_xdot0 / k_xdot) per drop height, interpolated linearly in |dz|
    # between the appendix values (0.25, 0.5) at -0.10 m and (0.2, 0.3) at -0.40 m.
    # The default keeps the appendix's k_xdot (0.25 -> 0.2) and sets both ratios to 0 (no pull to
    # the fixed desired speed); the appendix's ratios are 0.5 and 0.3.
    k_xdot_at_10cm: 0.25
    k_xdot0_ratio_at_10cm: 0.0
    k_xdot_at_40cm: 0.2
    k_xdot0_ratio_at_40cm: 0.0
  # Terrain shapes besides the step-down (a step-up is a positive stepdown.dz_m).
  terrain:
    # Step-up leg placement: on a higher ground the leg is flattened just enough that the foot is
    # this far above the new ground at apex (m); see config/README.md.
    step_up_clearance_m: 0.001
    # The experiment's pothole (the lowered force plate): down by pothole_dz_m at step 0, back up
    # after pothole_steps steps (results/sim/pothole.nc, compared with the experiment).
    pothole_dz_m: -0.10
    pothole_steps: 1
  stepdown:
    # Terrain steps at step 0 (m, negative = down, positive = a step-up).
    dz_m: [-0.10, -0.20, -0.30, -0.40]
    # Steps per simulated gait (after step -1).
    n_steps: 100
    # Recovered = dimensionless apex state (z/l0, xdot/sqrt(g l0), theta/rad, thetadot/sqrt(g/l0))
    # within this max-norm distance of the fixed point from that step on.
    recovery_tol: 0.01
  solver:
    # Integrator tolerances (the paper's ode113 used 1e-12).
    rtol: 1.0e-12
    atol: 1.0e-12
    # fast: numba-compiled DOP853; reference: scipy solve_ivp DOP853 with a pure-Python RHS.
    engine: fast
  # When a simulated runner counts as fallen (a fall is a result, not an error).
  falls:
    # CoM height above the current ground below which the runner has fallen (m).
    min_com_height_m: 0.5
    # Largest trunk angle magnitude from the vertical (deg).
    max_trunk_angle_deg: 60.0
    # A stance longer than this has no take-off (s).
    max_stance_time_s: 1.0
  # Samples per stance of the stored time series.
  n_normalised: 101
  # Scan of the VP controller over the step-down heights, to choose the controller default.
  # Controller scan over the step-down drops (one job per trunk measure): every combination of
  # the lists below is simulated over simulation.stepdown.dz_m (drops only) and searched for its
  # largest recoverable drop; the default controller above is the scan's choice (kvp_scan.nc).
  k_vp_scan:
    # VP gains scanned (-); 0 holds the VP angle fixed at -180 deg.
    k_vp: [0.0, 0.05, 0.125, 0.2]
    # Readings of dtheta_C scanned.
    trunk_measures: [mean_angle_last_step, apex_angle, apex_angle_change, mean_angle_change]
    # Desired-speed updates scanned.
    speed_references: [fixed, previous_apex, energy_equivalent]
    # Leg-angle gain k_xdot at -10 cm (s/m); the -40 cm gain is 0.8 times it (the appendix's schedule).
    k_xdot_at_10cm: [0.1, 0.25]
    # k_xdot0 / k_xdot at -10 cm; the -40 cm ratio is 0.6 times it (the appendix's schedule).
    k_xdot0_ratio_at_10cm: [0.0, 0.5]
    # Drops recovered within this many steps count as "in time" (n_recovered_in_time).
    within_steps: 20
  # Largest recoverable drop per scanned setting: bisection between 0 and lowest_m.
  max_drop:
    lowest_m: -0.60
    resolution_m: 0.01
    # Recovered = recovery status 'recovered' within this many steps.
    n_steps: 100
  # The verdict on the paper's recovery claim (results/tables/recovery_claims.csv).
  claims:
    # Drop whose step-1 numbers are compared with the paper's (m).
    dz_m: -0.10
    # "Recovers all four drops within about 15 steps".
    within_steps: 15
    # A setting fits the paper's step-1 numbers when the largest relative error is at most this.
    max_step1_residual: 0.10
  # Linearised apex return map at the base gait (results/sim/floquet.nc).
  floquet:
    # Central finite-difference step on the dimensionless state (checked against 4 times it).
    fd_step: 1.0e-5
    # Drop whose leg-angle gains the closed loop uses (the gains are scheduled by drop height).
    gain_dz_m: -0.10
  # Stability maps (results/sim/stability_map.nc), simulated with the default controller except
  # for the mapped parameters. config/studies-full.yaml has the benchmark's >= 10,000-gait maps.
  stability_map:
    # Drop heights of the drop x VP radius and drop x k_xdot0-share maps (m).
    dz_m: [-0.10, -0.20, -0.30, -0.40, -0.50, -0.60]
    # VP radii (m); the base gait is solved for each.
    r_vp_m: [0.20, 0.30, 0.40]
    # k_xdot0 / k_xdot, set at every drop.
    k_xdot0_share: [0.0, 0.25, 0.5]
    # VP gains and leg-angle gains (s/m, set at every drop) of the k_vp x k_xdot map.
    k_vp: [0.0, 0.05, 0.125, 0.2]
    k_xdot: [0.1, 0.25, 0.4]
    # Drop of the k_vp x k_xdot map (m).
    kvp_kxdot_dz_m: -0.30
    # Steps per gait.
    n_steps: 100
    # Jobs per map (each takes every parts-th value of the map's first axis); the small default maps
    # take about a second each, so one job per map (config/studies-full.yaml uses 4).
    parts: 1
  # General sweep: each list expands into grid points; chunks of chunk_size points are one job each.
  sweep:
    # Drop heights (m).
    dz_m: [-0.05, -0.10, -0.15, -0.20, -0.25, -0.30, -0.35, -0.40]
    # VP radii below the CoM (m).
    r_vp_m: [0.20, 0.30, 0.40]
    # Offsets of the VP angle applied from step 0 on the -180 deg base gait (deg); a VP angle other
    # than -180 deg has no periodic base gait.
    theta_vp_offset_deg: [-0.5, 0.0, 0.5]
    # Base-gait speeds (m/s).
    speed_m_per_s: [5.0]
    # VP gains (-).
    k_vp: [0.05, 0.125]
    # Controller axes: readings of dtheta_C, desired-speed updates, leg gains at -10 cm.
    trunk_measure: [apex_angle_change]
    speed_reference: [fixed]
    k_xdot_at_10cm: [0.25]
    k_xdot0_ratio_at_10cm: [0.5]
    # Grid points per job (Snakemake's per-job start-up is about a second).
    chunk_size: 50
    # Axes a chunk may span: its points share every other axis. Adding a value to an axis not listed
    # here runs only new chunks; more axes allow bigger chunks (the SLURM profile uses more).
    chunk_axes: [dz_m, theta_vp_offset_deg, k_vp]

# ---------------------------------------------------------------------------
# Experiment vs. model (paper section 4.3, appendix figures A4-A6).
compare:
  # Simulated step-down height (m) whose steps -1, 0, 1 are set beside the experiment's step 0
  # (V0, V10, C10); the paper uses the -10 cm drop. Must be one of simulation.stepdown.dz_m.
  dz_m: -0.10
