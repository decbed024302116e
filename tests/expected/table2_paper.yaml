# Reviewed expected values of the simulated base gait (Table 2 of the paper and the text around it).
# Each entry: the `property` row of results/tables/table2_gait_properties.csv, the paper's value,
# the tolerance of issue 4 item 3, and where the value stands in the paper. `abs: true` compares
# the magnitude (the pipeline reports braking impulses with the sign of the integral of Fx).
- property: Duty factor
  value: 26.2
  tol: 0.5
  source: "Table 2 (tab:GaitProperties), 'Duty factor 26.2 %'"
- property: Stance time
  value: 0.16
  tol: 0.01
  source: "Table 2, 'Stance time 0.16 s'"
- property: Forward speed
  value: 5.0
  tol: 0.01
  source: "Table 2, 'Forward speed 5 m/s' (the gait is solved at exactly this apex speed)"
- property: VP angle
  value: -180.0
  tol: 1.0e-9
  source: "Table 2, 'VP angle -180 deg' (a parameter of the base gait)"
- property: Trunk angular excursion
  value: 4.45
  tol: 0.05
  source: "Table 2, 'Trunk angular excursion 4.45 deg'"
- property: Leg angle at touch-down
  value: 66.0
  tol: 1.0
  source: "Table 2, 'Leg angle at touch-down 66 deg'"
- property: Peak vertical GRF
  value: 3.0
  tol: 0.15
  source: "Section 3.2.2: 'The peak vertical GRF magnitude of the equilibrium state is 3 BW'"
- property: Peak horizontal GRF
  value: 0.6
  tol: 0.1
  source: "Section 3.2.2: 'The peak horizontal GRF magnitude of the equilibrium state amounts to 0.6 BW'"
- property: Braking impulse (horizontal)
  value: 0.10
  tol: 0.02
  abs: true
  source: "Discussion 4.2: 'normalized horizontal impulses for both braking and propulsion intervals are the same at 0.1'"
- property: Propulsion impulse (horizontal)
  value: 0.10
  tol: 0.02
  source: "Discussion 4.2, as above"
- property: Net vertical impulse
  value: 1.0
  tol: 0.05
  source: "Section 3.2.2: 'the normalized vertical impulse increases from 1 to 1.4-2.2 at step 0' (equilibrium = 1)"
