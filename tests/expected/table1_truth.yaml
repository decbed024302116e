# Reviewed expectations of Table 1 (results/tables/table1_vp_statistics.csv) on the synthetic dataset.
# Each entry compares a Table 1 row (variable, step; every condition of the statistics) with the mean
# over subjects of a ground-truth column of results/dataset/ground_truth_subjects.csv, written by the
# generator (never by the analysis). `scale` converts the truth's SI unit to the table's unit;
# `abs_tol` / `rel_tol` are the tolerances of issue 3 ("Done when"): 90 % VP within 1.0 cm, impulses
# within 2 %, stance times within 3 ms, velocities within 0.02 m/s. The sources name the truth column.
rows:
- {variable: vp_x_90, steps: [-1, 0], truth: vp_x_m, scale: 100.0, abs_tol: 1.0,
   source: "ground_truth_subjects.csv:vp_x_m (model VP relative to the CoM, m); issue 3: 90 % VP within 1.0 cm"}
- {variable: vp_z_90, steps: [-1, 0], truth: vp_z_m, scale: 100.0, abs_tol: 1.0,
   source: "ground_truth_subjects.csv:vp_z_m; issue 3: 90 % VP within 1.0 cm"}
- {variable: impulse_brake_x, steps: [-1, 0], truth: impulse_brake_x_norm, scale: 1.0, rel_tol: 0.02,
   source: "ground_truth_subjects.csv:impulse_brake_x_norm; issue 3: impulses within 2 %"}
- {variable: impulse_brake_z, steps: [-1, 0], truth: impulse_brake_z_norm, scale: 1.0, rel_tol: 0.02,
   source: "ground_truth_subjects.csv:impulse_brake_z_norm; issue 3: impulses within 2 %"}
- {variable: impulse_prop_x, steps: [-1, 0], truth: impulse_prop_x_norm, scale: 1.0, rel_tol: 0.02,
   source: "ground_truth_subjects.csv:impulse_prop_x_norm; issue 3: impulses within 2 %"}
- {variable: impulse_prop_z, steps: [-1, 0], truth: impulse_prop_z_norm, scale: 1.0, rel_tol: 0.02,
   source: "ground_truth_subjects.csv:impulse_prop_z_norm; issue 3: impulses within 2 %"}
- {variable: stance_time, steps: [0], truth: stance_time_s, scale: 1.0, abs_tol: 0.003,
   source: "ground_truth_subjects.csv:stance_time_s; issue 3: stance times within 3 ms"}
- {variable: velocity, steps: [0], truth: speed_m_per_s, scale: 1.0, abs_tol: 0.02,
   source: "ground_truth_subjects.csv:speed_m_per_s; issue 3: velocities within 0.02 m/s"}

# R² of the 90 % fit window must land in the range the generator aims at (issue 2, item 4: "about
# 0.85-0.92"), in percent, for the condition means of Table 1.
r2_90_range_pct: [85.0, 92.0]
