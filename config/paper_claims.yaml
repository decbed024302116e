# The paper's numbers (Drama et al. 2020), one entry per number, and how vprun computes each.
# Fields and the expression helpers: src/vprun/reproduction/claims.py and evaluate.py; docs/reproduction.md.
# Values are typed from the paper (Table 1 cells read from its tabular); tolerance = half a unit of the
# last printed digit unless the entry says otherwise. data: experiment claims are not comparable on
# synthetic data. Rule `reproduction` writes results/reproduction/claims.csv from this file.
claims:
- id: t1.sm1.vp_x_100.V0.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPx 100 %, V0, mean across subjects
  unit: cm
  value: -2.9
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPx 100 %
    quote: '&$\mathrm{VPx_{100\%}}$ [\SI{\centi\meter}] & -2.9 & 2.9 & -8.5 & 3.5$^{a}$ & -8.6 & 3.1$^{a}$ & \textbf{0.000}
      & 224.38/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_x_100', step=-1, condition='V0')
- id: t1.sm1.vp_x_100.V0.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPx 100 %, V0, s.d. across subjects
  unit: cm
  value: 2.9
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPx 100 %
    quote: '&$\mathrm{VPx_{100\%}}$ [\SI{\centi\meter}] & -2.9 & 2.9 & -8.5 & 3.5$^{a}$ & -8.6 & 3.1$^{a}$ & \textbf{0.000}
      & 224.38/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='vp_x_100', step=-1, condition='V0')
- id: t1.sm1.vp_x_100.V10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPx 100 %, V10, mean across subjects
  unit: cm
  value: -8.5
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPx 100 %
    quote: '&$\mathrm{VPx_{100\%}}$ [\SI{\centi\meter}] & -2.9 & 2.9 & -8.5 & 3.5$^{a}$ & -8.6 & 3.1$^{a}$ & \textbf{0.000}
      & 224.38/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_x_100', step=-1, condition='V10')
- id: t1.sm1.vp_x_100.V10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPx 100 %, V10, s.d. across subjects
  unit: cm
  value: 3.5
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPx 100 %
    quote: '&$\mathrm{VPx_{100\%}}$ [\SI{\centi\meter}] & -2.9 & 2.9 & -8.5 & 3.5$^{a}$ & -8.6 & 3.1$^{a}$ & \textbf{0.000}
      & 224.38/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='vp_x_100', step=-1, condition='V10')
- id: t1.sm1.vp_x_100.C10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPx 100 %, C10, mean across subjects
  unit: cm
  value: -8.6
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPx 100 %
    quote: '&$\mathrm{VPx_{100\%}}$ [\SI{\centi\meter}] & -2.9 & 2.9 & -8.5 & 3.5$^{a}$ & -8.6 & 3.1$^{a}$ & \textbf{0.000}
      & 224.38/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_x_100', step=-1, condition='C10')
- id: t1.sm1.vp_x_100.C10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPx 100 %, C10, s.d. across subjects
  unit: cm
  value: 3.1
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPx 100 %
    quote: '&$\mathrm{VPx_{100\%}}$ [\SI{\centi\meter}] & -2.9 & 2.9 & -8.5 & 3.5$^{a}$ & -8.6 & 3.1$^{a}$ & \textbf{0.000}
      & 224.38/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='vp_x_100', step=-1, condition='C10')
- id: t1.sm1.vp_x_100.p
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPx 100 %, rm-ANOVA p-value
  unit: '1'
  value: 0.0
  tolerance: 0.0005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPx 100 %
    quote: '&$\mathrm{VPx_{100\%}}$ [\SI{\centi\meter}] & -2.9 & 2.9 & -8.5 & 3.5$^{a}$ & -8.6 & 3.1$^{a}$ & \textbf{0.000}
      & 224.38/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'p_value', variable='vp_x_100', step=-1, condition='V0')
- id: t1.sm1.vp_x_100.F
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPx 100 %, rm-ANOVA F
  unit: '1'
  value: 224.38
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPx 100 %
    quote: '&$\mathrm{VPx_{100\%}}$ [\SI{\centi\meter}] & -2.9 & 2.9 & -8.5 & 3.5$^{a}$ & -8.6 & 3.1$^{a}$ & \textbf{0.000}
      & 224.38/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'F', variable='vp_x_100', step=-1, condition='V0')
- id: t1.sm1.vp_x_100.eta2
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPx 100 %, generalised eta squared
  unit: '1'
  value: 0.01
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPx 100 %
    quote: '&$\mathrm{VPx_{100\%}}$ [\SI{\centi\meter}] & -2.9 & 2.9 & -8.5 & 3.5$^{a}$ & -8.6 & 3.1$^{a}$ & \textbf{0.000}
      & 224.38/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'eta2_g', variable='vp_x_100', step=-1, condition='V0')
- id: t1.sm1.vp_x_90.V0.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPx 90 %, V0, mean across subjects
  unit: cm
  value: -3.4
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPx 90 %
    quote: '&$\mathrm{VPx_{90\%}}$ [\SI{\centi\meter}] & -3.4 & 2.8 & -8.7 & 3.4$^{a}$ & -9.1 & 3.2$^{a}$ & \textbf{0.000}
      & 146.41/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_x_90', step=-1, condition='V0')
- id: t1.sm1.vp_x_90.V0.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPx 90 %, V0, s.d. across subjects
  unit: cm
  value: 2.8
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPx 90 %
    quote: '&$\mathrm{VPx_{90\%}}$ [\SI{\centi\meter}] & -3.4 & 2.8 & -8.7 & 3.4$^{a}$ & -9.1 & 3.2$^{a}$ & \textbf{0.000}
      & 146.41/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='vp_x_90', step=-1, condition='V0')
- id: t1.sm1.vp_x_90.V10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPx 90 %, V10, mean across subjects
  unit: cm
  value: -8.7
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPx 90 %
    quote: '&$\mathrm{VPx_{90\%}}$ [\SI{\centi\meter}] & -3.4 & 2.8 & -8.7 & 3.4$^{a}$ & -9.1 & 3.2$^{a}$ & \textbf{0.000}
      & 146.41/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_x_90', step=-1, condition='V10')
- id: t1.sm1.vp_x_90.V10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPx 90 %, V10, s.d. across subjects
  unit: cm
  value: 3.4
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPx 90 %
    quote: '&$\mathrm{VPx_{90\%}}$ [\SI{\centi\meter}] & -3.4 & 2.8 & -8.7 & 3.4$^{a}$ & -9.1 & 3.2$^{a}$ & \textbf{0.000}
      & 146.41/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='vp_x_90', step=-1, condition='V10')
- id: t1.sm1.vp_x_90.C10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPx 90 %, C10, mean across subjects
  unit: cm
  value: -9.1
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPx 90 %
    quote: '&$\mathrm{VPx_{90\%}}$ [\SI{\centi\meter}] & -3.4 & 2.8 & -8.7 & 3.4$^{a}$ & -9.1 & 3.2$^{a}$ & \textbf{0.000}
      & 146.41/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_x_90', step=-1, condition='C10')
- id: t1.sm1.vp_x_90.C10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPx 90 %, C10, s.d. across subjects
  unit: cm
  value: 3.2
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPx 90 %
    quote: '&$\mathrm{VPx_{90\%}}$ [\SI{\centi\meter}] & -3.4 & 2.8 & -8.7 & 3.4$^{a}$ & -9.1 & 3.2$^{a}$ & \textbf{0.000}
      & 146.41/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='vp_x_90', step=-1, condition='C10')
- id: t1.sm1.vp_x_90.p
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPx 90 %, rm-ANOVA p-value
  unit: '1'
  value: 0.0
  tolerance: 0.0005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPx 90 %
    quote: '&$\mathrm{VPx_{90\%}}$ [\SI{\centi\meter}] & -3.4 & 2.8 & -8.7 & 3.4$^{a}$ & -9.1 & 3.2$^{a}$ & \textbf{0.000}
      & 146.41/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'p_value', variable='vp_x_90', step=-1, condition='V0')
- id: t1.sm1.vp_x_90.F
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPx 90 %, rm-ANOVA F
  unit: '1'
  value: 146.41
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPx 90 %
    quote: '&$\mathrm{VPx_{90\%}}$ [\SI{\centi\meter}] & -3.4 & 2.8 & -8.7 & 3.4$^{a}$ & -9.1 & 3.2$^{a}$ & \textbf{0.000}
      & 146.41/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'F', variable='vp_x_90', step=-1, condition='V0')
- id: t1.sm1.vp_x_90.eta2
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPx 90 %, generalised eta squared
  unit: '1'
  value: 0.01
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPx 90 %
    quote: '&$\mathrm{VPx_{90\%}}$ [\SI{\centi\meter}] & -3.4 & 2.8 & -8.7 & 3.4$^{a}$ & -9.1 & 3.2$^{a}$ & \textbf{0.000}
      & 146.41/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'eta2_g', variable='vp_x_90', step=-1, condition='V0')
- id: t1.sm1.vp_z_100.V0.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPz 100 %, V0, mean across subjects
  unit: cm
  value: -31.5
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPz 100 %
    quote: '&$\mathrm{VPz_{100\%}}$ [\SI{\centi\meter}] & -31.5 & 4.9 & -31.3 & 5.0 & -31.7 & 6.6 & 0.965 & 0.04/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_100', step=-1, condition='V0')
- id: t1.sm1.vp_z_100.V0.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPz 100 %, V0, s.d. across subjects
  unit: cm
  value: 4.9
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPz 100 %
    quote: '&$\mathrm{VPz_{100\%}}$ [\SI{\centi\meter}] & -31.5 & 4.9 & -31.3 & 5.0 & -31.7 & 6.6 & 0.965 & 0.04/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='vp_z_100', step=-1, condition='V0')
- id: t1.sm1.vp_z_100.V10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPz 100 %, V10, mean across subjects
  unit: cm
  value: -31.3
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPz 100 %
    quote: '&$\mathrm{VPz_{100\%}}$ [\SI{\centi\meter}] & -31.5 & 4.9 & -31.3 & 5.0 & -31.7 & 6.6 & 0.965 & 0.04/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_100', step=-1, condition='V10')
- id: t1.sm1.vp_z_100.V10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPz 100 %, V10, s.d. across subjects
  unit: cm
  value: 5.0
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPz 100 %
    quote: '&$\mathrm{VPz_{100\%}}$ [\SI{\centi\meter}] & -31.5 & 4.9 & -31.3 & 5.0 & -31.7 & 6.6 & 0.965 & 0.04/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='vp_z_100', step=-1, condition='V10')
- id: t1.sm1.vp_z_100.C10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPz 100 %, C10, mean across subjects
  unit: cm
  value: -31.7
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPz 100 %
    quote: '&$\mathrm{VPz_{100\%}}$ [\SI{\centi\meter}] & -31.5 & 4.9 & -31.3 & 5.0 & -31.7 & 6.6 & 0.965 & 0.04/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_100', step=-1, condition='C10')
- id: t1.sm1.vp_z_100.C10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPz 100 %, C10, s.d. across subjects
  unit: cm
  value: 6.6
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPz 100 %
    quote: '&$\mathrm{VPz_{100\%}}$ [\SI{\centi\meter}] & -31.5 & 4.9 & -31.3 & 5.0 & -31.7 & 6.6 & 0.965 & 0.04/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='vp_z_100', step=-1, condition='C10')
- id: t1.sm1.vp_z_100.p
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPz 100 %, rm-ANOVA p-value
  unit: '1'
  value: 0.965
  tolerance: 0.0005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPz 100 %
    quote: '&$\mathrm{VPz_{100\%}}$ [\SI{\centi\meter}] & -31.5 & 4.9 & -31.3 & 5.0 & -31.7 & 6.6 & 0.965 & 0.04/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'p_value', variable='vp_z_100', step=-1, condition='V0')
- id: t1.sm1.vp_z_100.F
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPz 100 %, rm-ANOVA F
  unit: '1'
  value: 0.04
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPz 100 %
    quote: '&$\mathrm{VPz_{100\%}}$ [\SI{\centi\meter}] & -31.5 & 4.9 & -31.3 & 5.0 & -31.7 & 6.6 & 0.965 & 0.04/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'F', variable='vp_z_100', step=-1, condition='V0')
- id: t1.sm1.vp_z_100.eta2
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPz 100 %, generalised eta squared
  unit: '1'
  value: 0.0
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPz 100 %
    quote: '&$\mathrm{VPz_{100\%}}$ [\SI{\centi\meter}] & -31.5 & 4.9 & -31.3 & 5.0 & -31.7 & 6.6 & 0.965 & 0.04/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'eta2_g', variable='vp_z_100', step=-1, condition='V0')
- id: t1.sm1.vp_z_90.V0.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPz 90 %, V0, mean across subjects
  unit: cm
  value: -30.8
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPz 90 %
    quote: '&$\mathrm{VPz_{90\%}}$ [\SI{\centi\meter}] & -30.8 & 5.8 & -30.7 & 5.2 & -31.5 & 6.5 & 0.997 & 0.23/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_90', step=-1, condition='V0')
- id: t1.sm1.vp_z_90.V0.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPz 90 %, V0, s.d. across subjects
  unit: cm
  value: 5.8
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPz 90 %
    quote: '&$\mathrm{VPz_{90\%}}$ [\SI{\centi\meter}] & -30.8 & 5.8 & -30.7 & 5.2 & -31.5 & 6.5 & 0.997 & 0.23/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='vp_z_90', step=-1, condition='V0')
- id: t1.sm1.vp_z_90.V10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPz 90 %, V10, mean across subjects
  unit: cm
  value: -30.7
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPz 90 %
    quote: '&$\mathrm{VPz_{90\%}}$ [\SI{\centi\meter}] & -30.8 & 5.8 & -30.7 & 5.2 & -31.5 & 6.5 & 0.997 & 0.23/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_90', step=-1, condition='V10')
- id: t1.sm1.vp_z_90.V10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPz 90 %, V10, s.d. across subjects
  unit: cm
  value: 5.2
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPz 90 %
    quote: '&$\mathrm{VPz_{90\%}}$ [\SI{\centi\meter}] & -30.8 & 5.8 & -30.7 & 5.2 & -31.5 & 6.5 & 0.997 & 0.23/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='vp_z_90', step=-1, condition='V10')
- id: t1.sm1.vp_z_90.C10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPz 90 %, C10, mean across subjects
  unit: cm
  value: -31.5
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPz 90 %
    quote: '&$\mathrm{VPz_{90\%}}$ [\SI{\centi\meter}] & -30.8 & 5.8 & -30.7 & 5.2 & -31.5 & 6.5 & 0.997 & 0.23/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_90', step=-1, condition='C10')
- id: t1.sm1.vp_z_90.C10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPz 90 %, C10, s.d. across subjects
  unit: cm
  value: 6.5
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPz 90 %
    quote: '&$\mathrm{VPz_{90\%}}$ [\SI{\centi\meter}] & -30.8 & 5.8 & -30.7 & 5.2 & -31.5 & 6.5 & 0.997 & 0.23/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='vp_z_90', step=-1, condition='C10')
- id: t1.sm1.vp_z_90.p
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPz 90 %, rm-ANOVA p-value
  unit: '1'
  value: 0.997
  tolerance: 0.0005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPz 90 %
    quote: '&$\mathrm{VPz_{90\%}}$ [\SI{\centi\meter}] & -30.8 & 5.8 & -30.7 & 5.2 & -31.5 & 6.5 & 0.997 & 0.23/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'p_value', variable='vp_z_90', step=-1, condition='V0')
- id: t1.sm1.vp_z_90.F
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPz 90 %, rm-ANOVA F
  unit: '1'
  value: 0.23
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPz 90 %
    quote: '&$\mathrm{VPz_{90\%}}$ [\SI{\centi\meter}] & -30.8 & 5.8 & -30.7 & 5.2 & -31.5 & 6.5 & 0.997 & 0.23/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'F', variable='vp_z_90', step=-1, condition='V0')
- id: t1.sm1.vp_z_90.eta2
  section: 3.1 Experimental results
  quantity: Table 1, step -1, VPz 90 %, generalised eta squared
  unit: '1'
  value: 0.0
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row VPz 90 %
    quote: '&$\mathrm{VPz_{90\%}}$ [\SI{\centi\meter}] & -30.8 & 5.8 & -30.7 & 5.2 & -31.5 & 6.5 & 0.997 & 0.23/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'eta2_g', variable='vp_z_90', step=-1, condition='V0')
- id: t1.sm1.r2_100.V0.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, R² 100 %, V0, mean across subjects
  unit: '%'
  value: 76.0
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row R² 100 %
    quote: '&$R_\mathrm{100\%}^{2}$ [\SI{\percent}\!] & 76.0 & 14.6 & 79.0 & 12.1 & 77.3 & 13.2 & 0.424 & 0.90/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='r2_100', step=-1, condition='V0')
- id: t1.sm1.r2_100.V0.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, R² 100 %, V0, s.d. across subjects
  unit: '%'
  value: 14.6
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row R² 100 %
    quote: '&$R_\mathrm{100\%}^{2}$ [\SI{\percent}\!] & 76.0 & 14.6 & 79.0 & 12.1 & 77.3 & 13.2 & 0.424 & 0.90/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='r2_100', step=-1, condition='V0')
- id: t1.sm1.r2_100.V10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, R² 100 %, V10, mean across subjects
  unit: '%'
  value: 79.0
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row R² 100 %
    quote: '&$R_\mathrm{100\%}^{2}$ [\SI{\percent}\!] & 76.0 & 14.6 & 79.0 & 12.1 & 77.3 & 13.2 & 0.424 & 0.90/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='r2_100', step=-1, condition='V10')
- id: t1.sm1.r2_100.V10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, R² 100 %, V10, s.d. across subjects
  unit: '%'
  value: 12.1
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row R² 100 %
    quote: '&$R_\mathrm{100\%}^{2}$ [\SI{\percent}\!] & 76.0 & 14.6 & 79.0 & 12.1 & 77.3 & 13.2 & 0.424 & 0.90/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='r2_100', step=-1, condition='V10')
- id: t1.sm1.r2_100.C10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, R² 100 %, C10, mean across subjects
  unit: '%'
  value: 77.3
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row R² 100 %
    quote: '&$R_\mathrm{100\%}^{2}$ [\SI{\percent}\!] & 76.0 & 14.6 & 79.0 & 12.1 & 77.3 & 13.2 & 0.424 & 0.90/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='r2_100', step=-1, condition='C10')
- id: t1.sm1.r2_100.C10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, R² 100 %, C10, s.d. across subjects
  unit: '%'
  value: 13.2
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row R² 100 %
    quote: '&$R_\mathrm{100\%}^{2}$ [\SI{\percent}\!] & 76.0 & 14.6 & 79.0 & 12.1 & 77.3 & 13.2 & 0.424 & 0.90/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='r2_100', step=-1, condition='C10')
- id: t1.sm1.r2_100.p
  section: 3.1 Experimental results
  quantity: Table 1, step -1, R² 100 %, rm-ANOVA p-value
  unit: '1'
  value: 0.424
  tolerance: 0.0005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row R² 100 %
    quote: '&$R_\mathrm{100\%}^{2}$ [\SI{\percent}\!] & 76.0 & 14.6 & 79.0 & 12.1 & 77.3 & 13.2 & 0.424 & 0.90/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'p_value', variable='r2_100', step=-1, condition='V0')
- id: t1.sm1.r2_100.F
  section: 3.1 Experimental results
  quantity: Table 1, step -1, R² 100 %, rm-ANOVA F
  unit: '1'
  value: 0.9
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row R² 100 %
    quote: '&$R_\mathrm{100\%}^{2}$ [\SI{\percent}\!] & 76.0 & 14.6 & 79.0 & 12.1 & 77.3 & 13.2 & 0.424 & 0.90/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'F', variable='r2_100', step=-1, condition='V0')
- id: t1.sm1.r2_100.eta2
  section: 3.1 Experimental results
  quantity: Table 1, step -1, R² 100 %, generalised eta squared
  unit: '1'
  value: 0.0
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row R² 100 %
    quote: '&$R_\mathrm{100\%}^{2}$ [\SI{\percent}\!] & 76.0 & 14.6 & 79.0 & 12.1 & 77.3 & 13.2 & 0.424 & 0.90/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'eta2_g', variable='r2_100', step=-1, condition='V0')
- id: t1.sm1.r2_90.V0.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, R² 90 %, V0, mean across subjects
  unit: '%'
  value: 88.1
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row R² 90 %
    quote: '&$R_\mathrm{90\%}^{2}$ [\SI{\percent}\!] & 88.1 & 3.4 & 89.4 & 3.4 & 88.5 & 3.1 & 0.411 & 1.45/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='r2_90', step=-1, condition='V0')
- id: t1.sm1.r2_90.V0.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, R² 90 %, V0, s.d. across subjects
  unit: '%'
  value: 3.4
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row R² 90 %
    quote: '&$R_\mathrm{90\%}^{2}$ [\SI{\percent}\!] & 88.1 & 3.4 & 89.4 & 3.4 & 88.5 & 3.1 & 0.411 & 1.45/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='r2_90', step=-1, condition='V0')
- id: t1.sm1.r2_90.V10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, R² 90 %, V10, mean across subjects
  unit: '%'
  value: 89.4
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row R² 90 %
    quote: '&$R_\mathrm{90\%}^{2}$ [\SI{\percent}\!] & 88.1 & 3.4 & 89.4 & 3.4 & 88.5 & 3.1 & 0.411 & 1.45/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='r2_90', step=-1, condition='V10')
- id: t1.sm1.r2_90.V10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, R² 90 %, V10, s.d. across subjects
  unit: '%'
  value: 3.4
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row R² 90 %
    quote: '&$R_\mathrm{90\%}^{2}$ [\SI{\percent}\!] & 88.1 & 3.4 & 89.4 & 3.4 & 88.5 & 3.1 & 0.411 & 1.45/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='r2_90', step=-1, condition='V10')
- id: t1.sm1.r2_90.C10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, R² 90 %, C10, mean across subjects
  unit: '%'
  value: 88.5
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row R² 90 %
    quote: '&$R_\mathrm{90\%}^{2}$ [\SI{\percent}\!] & 88.1 & 3.4 & 89.4 & 3.4 & 88.5 & 3.1 & 0.411 & 1.45/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='r2_90', step=-1, condition='C10')
- id: t1.sm1.r2_90.C10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, R² 90 %, C10, s.d. across subjects
  unit: '%'
  value: 3.1
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step -1, row R² 90 %
    quote: '&$R_\mathrm{90\%}^{2}$ [\SI{\percent}\!] & 88.1 & 3.4 & 89.4 & 3.4 & 88.5 & 3.1 & 0.411 & 1.45/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='r2_90', step=-1, condition='C10')
- id: t1.sm1.r2_90.p
  section: 3.1 Experimental results
  quantity: Table 1, step -1, R² 90 %, rm-ANOVA p-value
  unit: '1'
  value: 0.411
  tolerance: 0.0005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row R² 90 %
    quote: '&$R_\mathrm{90\%}^{2}$ [\SI{\percent}\!] & 88.1 & 3.4 & 89.4 & 3.4 & 88.5 & 3.1 & 0.411 & 1.45/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'p_value', variable='r2_90', step=-1, condition='V0')
- id: t1.sm1.r2_90.F
  section: 3.1 Experimental results
  quantity: Table 1, step -1, R² 90 %, rm-ANOVA F
  unit: '1'
  value: 1.45
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row R² 90 %
    quote: '&$R_\mathrm{90\%}^{2}$ [\SI{\percent}\!] & 88.1 & 3.4 & 89.4 & 3.4 & 88.5 & 3.1 & 0.411 & 1.45/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'F', variable='r2_90', step=-1, condition='V0')
- id: t1.sm1.r2_90.eta2
  section: 3.1 Experimental results
  quantity: Table 1, step -1, R² 90 %, generalised eta squared
  unit: '1'
  value: 0.0
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row R² 90 %
    quote: '&$R_\mathrm{90\%}^{2}$ [\SI{\percent}\!] & 88.1 & 3.4 & 89.4 & 3.4 & 88.5 & 3.1 & 0.411 & 1.45/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'eta2_g', variable='r2_90', step=-1, condition='V0')
- id: t1.sm1.impulse_brake_x.V0.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, braking impulse x, V0, mean across subjects
  unit: '1'
  value: -0.05
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row braking impulse x
    quote: '&$\vec{p}_\mathrm{brake,x}$ & -0.05 & 0.02 & -0.05 & 0.02 & -0.04 & 0.02 & 0.162 & 2.02/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_brake_x', step=-1, condition='V0')
- id: t1.sm1.impulse_brake_x.V0.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, braking impulse x, V0, s.d. across subjects
  unit: '1'
  value: 0.02
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row braking impulse x
    quote: '&$\vec{p}_\mathrm{brake,x}$ & -0.05 & 0.02 & -0.05 & 0.02 & -0.04 & 0.02 & 0.162 & 2.02/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='impulse_brake_x', step=-1, condition='V0')
- id: t1.sm1.impulse_brake_x.V10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, braking impulse x, V10, mean across subjects
  unit: '1'
  value: -0.05
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row braking impulse x
    quote: '&$\vec{p}_\mathrm{brake,x}$ & -0.05 & 0.02 & -0.05 & 0.02 & -0.04 & 0.02 & 0.162 & 2.02/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_brake_x', step=-1, condition='V10')
- id: t1.sm1.impulse_brake_x.V10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, braking impulse x, V10, s.d. across subjects
  unit: '1'
  value: 0.02
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row braking impulse x
    quote: '&$\vec{p}_\mathrm{brake,x}$ & -0.05 & 0.02 & -0.05 & 0.02 & -0.04 & 0.02 & 0.162 & 2.02/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='impulse_brake_x', step=-1, condition='V10')
- id: t1.sm1.impulse_brake_x.C10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, braking impulse x, C10, mean across subjects
  unit: '1'
  value: -0.04
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row braking impulse x
    quote: '&$\vec{p}_\mathrm{brake,x}$ & -0.05 & 0.02 & -0.05 & 0.02 & -0.04 & 0.02 & 0.162 & 2.02/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_brake_x', step=-1, condition='C10')
- id: t1.sm1.impulse_brake_x.C10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, braking impulse x, C10, s.d. across subjects
  unit: '1'
  value: 0.02
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row braking impulse x
    quote: '&$\vec{p}_\mathrm{brake,x}$ & -0.05 & 0.02 & -0.05 & 0.02 & -0.04 & 0.02 & 0.162 & 2.02/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='impulse_brake_x', step=-1, condition='C10')
- id: t1.sm1.impulse_brake_x.p
  section: 3.1 Experimental results
  quantity: Table 1, step -1, braking impulse x, rm-ANOVA p-value
  unit: '1'
  value: 0.162
  tolerance: 0.0005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row braking impulse x
    quote: '&$\vec{p}_\mathrm{brake,x}$ & -0.05 & 0.02 & -0.05 & 0.02 & -0.04 & 0.02 & 0.162 & 2.02/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'p_value', variable='impulse_brake_x', step=-1, condition='V0')
- id: t1.sm1.impulse_brake_x.F
  section: 3.1 Experimental results
  quantity: Table 1, step -1, braking impulse x, rm-ANOVA F
  unit: '1'
  value: 2.02
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row braking impulse x
    quote: '&$\vec{p}_\mathrm{brake,x}$ & -0.05 & 0.02 & -0.05 & 0.02 & -0.04 & 0.02 & 0.162 & 2.02/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'F', variable='impulse_brake_x', step=-1, condition='V0')
- id: t1.sm1.impulse_brake_x.eta2
  section: 3.1 Experimental results
  quantity: Table 1, step -1, braking impulse x, generalised eta squared
  unit: '1'
  value: 0.0
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row braking impulse x
    quote: '&$\vec{p}_\mathrm{brake,x}$ & -0.05 & 0.02 & -0.05 & 0.02 & -0.04 & 0.02 & 0.162 & 2.02/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'eta2_g', variable='impulse_brake_x', step=-1, condition='V0')
- id: t1.sm1.impulse_brake_z.V0.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, braking impulse z, V0, mean across subjects
  unit: '1'
  value: 0.53
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row braking impulse z
    quote: '&$\vec{p}_\mathrm{brake,z}$ & 0.53 & 0.11 & 0.47 & 0.10 & 0.49 & 0.06 & 0.051 & 3.53/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_brake_z', step=-1, condition='V0')
- id: t1.sm1.impulse_brake_z.V0.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, braking impulse z, V0, s.d. across subjects
  unit: '1'
  value: 0.11
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row braking impulse z
    quote: '&$\vec{p}_\mathrm{brake,z}$ & 0.53 & 0.11 & 0.47 & 0.10 & 0.49 & 0.06 & 0.051 & 3.53/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='impulse_brake_z', step=-1, condition='V0')
- id: t1.sm1.impulse_brake_z.V10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, braking impulse z, V10, mean across subjects
  unit: '1'
  value: 0.47
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row braking impulse z
    quote: '&$\vec{p}_\mathrm{brake,z}$ & 0.53 & 0.11 & 0.47 & 0.10 & 0.49 & 0.06 & 0.051 & 3.53/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_brake_z', step=-1, condition='V10')
- id: t1.sm1.impulse_brake_z.V10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, braking impulse z, V10, s.d. across subjects
  unit: '1'
  value: 0.1
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row braking impulse z
    quote: '&$\vec{p}_\mathrm{brake,z}$ & 0.53 & 0.11 & 0.47 & 0.10 & 0.49 & 0.06 & 0.051 & 3.53/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='impulse_brake_z', step=-1, condition='V10')
- id: t1.sm1.impulse_brake_z.C10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, braking impulse z, C10, mean across subjects
  unit: '1'
  value: 0.49
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row braking impulse z
    quote: '&$\vec{p}_\mathrm{brake,z}$ & 0.53 & 0.11 & 0.47 & 0.10 & 0.49 & 0.06 & 0.051 & 3.53/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_brake_z', step=-1, condition='C10')
- id: t1.sm1.impulse_brake_z.C10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, braking impulse z, C10, s.d. across subjects
  unit: '1'
  value: 0.06
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row braking impulse z
    quote: '&$\vec{p}_\mathrm{brake,z}$ & 0.53 & 0.11 & 0.47 & 0.10 & 0.49 & 0.06 & 0.051 & 3.53/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='impulse_brake_z', step=-1, condition='C10')
- id: t1.sm1.impulse_brake_z.p
  section: 3.1 Experimental results
  quantity: Table 1, step -1, braking impulse z, rm-ANOVA p-value
  unit: '1'
  value: 0.051
  tolerance: 0.0005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row braking impulse z
    quote: '&$\vec{p}_\mathrm{brake,z}$ & 0.53 & 0.11 & 0.47 & 0.10 & 0.49 & 0.06 & 0.051 & 3.53/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'p_value', variable='impulse_brake_z', step=-1, condition='V0')
- id: t1.sm1.impulse_brake_z.F
  section: 3.1 Experimental results
  quantity: Table 1, step -1, braking impulse z, rm-ANOVA F
  unit: '1'
  value: 3.53
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row braking impulse z
    quote: '&$\vec{p}_\mathrm{brake,z}$ & 0.53 & 0.11 & 0.47 & 0.10 & 0.49 & 0.06 & 0.051 & 3.53/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'F', variable='impulse_brake_z', step=-1, condition='V0')
- id: t1.sm1.impulse_brake_z.eta2
  section: 3.1 Experimental results
  quantity: Table 1, step -1, braking impulse z, generalised eta squared
  unit: '1'
  value: 0.01
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row braking impulse z
    quote: '&$\vec{p}_\mathrm{brake,z}$ & 0.53 & 0.11 & 0.47 & 0.10 & 0.49 & 0.06 & 0.051 & 3.53/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'eta2_g', variable='impulse_brake_z', step=-1, condition='V0')
- id: t1.sm1.impulse_prop_x.V0.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, propulsion impulse x, V0, mean across subjects
  unit: '1'
  value: 0.11
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row propulsion impulse x
    quote: '&$\vec{p}_\mathrm{prop,x}$ & 0.11 & 0.01 & 0.12 & 0.02 & 0.11 & 0.01 & 0.078 & 2.94/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_prop_x', step=-1, condition='V0')
- id: t1.sm1.impulse_prop_x.V0.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, propulsion impulse x, V0, s.d. across subjects
  unit: '1'
  value: 0.01
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row propulsion impulse x
    quote: '&$\vec{p}_\mathrm{prop,x}$ & 0.11 & 0.01 & 0.12 & 0.02 & 0.11 & 0.01 & 0.078 & 2.94/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='impulse_prop_x', step=-1, condition='V0')
- id: t1.sm1.impulse_prop_x.V10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, propulsion impulse x, V10, mean across subjects
  unit: '1'
  value: 0.12
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row propulsion impulse x
    quote: '&$\vec{p}_\mathrm{prop,x}$ & 0.11 & 0.01 & 0.12 & 0.02 & 0.11 & 0.01 & 0.078 & 2.94/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_prop_x', step=-1, condition='V10')
- id: t1.sm1.impulse_prop_x.V10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, propulsion impulse x, V10, s.d. across subjects
  unit: '1'
  value: 0.02
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row propulsion impulse x
    quote: '&$\vec{p}_\mathrm{prop,x}$ & 0.11 & 0.01 & 0.12 & 0.02 & 0.11 & 0.01 & 0.078 & 2.94/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='impulse_prop_x', step=-1, condition='V10')
- id: t1.sm1.impulse_prop_x.C10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, propulsion impulse x, C10, mean across subjects
  unit: '1'
  value: 0.11
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row propulsion impulse x
    quote: '&$\vec{p}_\mathrm{prop,x}$ & 0.11 & 0.01 & 0.12 & 0.02 & 0.11 & 0.01 & 0.078 & 2.94/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_prop_x', step=-1, condition='C10')
- id: t1.sm1.impulse_prop_x.C10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, propulsion impulse x, C10, s.d. across subjects
  unit: '1'
  value: 0.01
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row propulsion impulse x
    quote: '&$\vec{p}_\mathrm{prop,x}$ & 0.11 & 0.01 & 0.12 & 0.02 & 0.11 & 0.01 & 0.078 & 2.94/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='impulse_prop_x', step=-1, condition='C10')
- id: t1.sm1.impulse_prop_x.p
  section: 3.1 Experimental results
  quantity: Table 1, step -1, propulsion impulse x, rm-ANOVA p-value
  unit: '1'
  value: 0.078
  tolerance: 0.0005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row propulsion impulse x
    quote: '&$\vec{p}_\mathrm{prop,x}$ & 0.11 & 0.01 & 0.12 & 0.02 & 0.11 & 0.01 & 0.078 & 2.94/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'p_value', variable='impulse_prop_x', step=-1, condition='V0')
- id: t1.sm1.impulse_prop_x.F
  section: 3.1 Experimental results
  quantity: Table 1, step -1, propulsion impulse x, rm-ANOVA F
  unit: '1'
  value: 2.94
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row propulsion impulse x
    quote: '&$\vec{p}_\mathrm{prop,x}$ & 0.11 & 0.01 & 0.12 & 0.02 & 0.11 & 0.01 & 0.078 & 2.94/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'F', variable='impulse_prop_x', step=-1, condition='V0')
- id: t1.sm1.impulse_prop_x.eta2
  section: 3.1 Experimental results
  quantity: Table 1, step -1, propulsion impulse x, generalised eta squared
  unit: '1'
  value: 0.0
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row propulsion impulse x
    quote: '&$\vec{p}_\mathrm{prop,x}$ & 0.11 & 0.01 & 0.12 & 0.02 & 0.11 & 0.01 & 0.078 & 2.94/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'eta2_g', variable='impulse_prop_x', step=-1, condition='V0')
- id: t1.sm1.impulse_prop_z.V0.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, propulsion impulse z, V0, mean across subjects
  unit: '1'
  value: 0.56
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row propulsion impulse z
    quote: '&$\vec{p}_\mathrm{prop,z}$ & 0.56 & 0.02 & 0.57 & 0.04 & 0.55 & 0.04 & 0.421 & 0.91/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_prop_z', step=-1, condition='V0')
- id: t1.sm1.impulse_prop_z.V0.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, propulsion impulse z, V0, s.d. across subjects
  unit: '1'
  value: 0.02
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row propulsion impulse z
    quote: '&$\vec{p}_\mathrm{prop,z}$ & 0.56 & 0.02 & 0.57 & 0.04 & 0.55 & 0.04 & 0.421 & 0.91/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='impulse_prop_z', step=-1, condition='V0')
- id: t1.sm1.impulse_prop_z.V10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, propulsion impulse z, V10, mean across subjects
  unit: '1'
  value: 0.57
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row propulsion impulse z
    quote: '&$\vec{p}_\mathrm{prop,z}$ & 0.56 & 0.02 & 0.57 & 0.04 & 0.55 & 0.04 & 0.421 & 0.91/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_prop_z', step=-1, condition='V10')
- id: t1.sm1.impulse_prop_z.V10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, propulsion impulse z, V10, s.d. across subjects
  unit: '1'
  value: 0.04
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row propulsion impulse z
    quote: '&$\vec{p}_\mathrm{prop,z}$ & 0.56 & 0.02 & 0.57 & 0.04 & 0.55 & 0.04 & 0.421 & 0.91/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='impulse_prop_z', step=-1, condition='V10')
- id: t1.sm1.impulse_prop_z.C10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step -1, propulsion impulse z, C10, mean across subjects
  unit: '1'
  value: 0.55
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row propulsion impulse z
    quote: '&$\vec{p}_\mathrm{prop,z}$ & 0.56 & 0.02 & 0.57 & 0.04 & 0.55 & 0.04 & 0.421 & 0.91/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_prop_z', step=-1, condition='C10')
- id: t1.sm1.impulse_prop_z.C10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step -1, propulsion impulse z, C10, s.d. across subjects
  unit: '1'
  value: 0.04
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row propulsion impulse z
    quote: '&$\vec{p}_\mathrm{prop,z}$ & 0.56 & 0.02 & 0.57 & 0.04 & 0.55 & 0.04 & 0.421 & 0.91/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='impulse_prop_z', step=-1, condition='C10')
- id: t1.sm1.impulse_prop_z.p
  section: 3.1 Experimental results
  quantity: Table 1, step -1, propulsion impulse z, rm-ANOVA p-value
  unit: '1'
  value: 0.421
  tolerance: 0.0005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row propulsion impulse z
    quote: '&$\vec{p}_\mathrm{prop,z}$ & 0.56 & 0.02 & 0.57 & 0.04 & 0.55 & 0.04 & 0.421 & 0.91/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'p_value', variable='impulse_prop_z', step=-1, condition='V0')
- id: t1.sm1.impulse_prop_z.F
  section: 3.1 Experimental results
  quantity: Table 1, step -1, propulsion impulse z, rm-ANOVA F
  unit: '1'
  value: 0.91
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row propulsion impulse z
    quote: '&$\vec{p}_\mathrm{prop,z}$ & 0.56 & 0.02 & 0.57 & 0.04 & 0.55 & 0.04 & 0.421 & 0.91/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'F', variable='impulse_prop_z', step=-1, condition='V0')
- id: t1.sm1.impulse_prop_z.eta2
  section: 3.1 Experimental results
  quantity: Table 1, step -1, propulsion impulse z, generalised eta squared
  unit: '1'
  value: 0.0
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step -1, row propulsion impulse z
    quote: '&$\vec{p}_\mathrm{prop,z}$ & 0.56 & 0.02 & 0.57 & 0.04 & 0.55 & 0.04 & 0.421 & 0.91/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'eta2_g', variable='impulse_prop_z', step=-1, condition='V0')
- id: t1.s0.vp_x_100.V0.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPx 100 %, V0, mean across subjects
  unit: cm
  value: -2.8
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPx 100 %
    quote: '&$\mathrm{VPx_{100\%}}$ [\SI{\centi\meter}] & -2.8 & 4.5 & -4.0 & 4.6$^{a}$ & -7.1 & 5.1$^{a}$ & \textbf{0.014}
      & 7.95/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_x_100', step=0, condition='V0')
- id: t1.s0.vp_x_100.V0.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPx 100 %, V0, s.d. across subjects
  unit: cm
  value: 4.5
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPx 100 %
    quote: '&$\mathrm{VPx_{100\%}}$ [\SI{\centi\meter}] & -2.8 & 4.5 & -4.0 & 4.6$^{a}$ & -7.1 & 5.1$^{a}$ & \textbf{0.014}
      & 7.95/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='vp_x_100', step=0, condition='V0')
- id: t1.s0.vp_x_100.V10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPx 100 %, V10, mean across subjects
  unit: cm
  value: -4.0
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPx 100 %
    quote: '&$\mathrm{VPx_{100\%}}$ [\SI{\centi\meter}] & -2.8 & 4.5 & -4.0 & 4.6$^{a}$ & -7.1 & 5.1$^{a}$ & \textbf{0.014}
      & 7.95/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_x_100', step=0, condition='V10')
- id: t1.s0.vp_x_100.V10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPx 100 %, V10, s.d. across subjects
  unit: cm
  value: 4.6
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPx 100 %
    quote: '&$\mathrm{VPx_{100\%}}$ [\SI{\centi\meter}] & -2.8 & 4.5 & -4.0 & 4.6$^{a}$ & -7.1 & 5.1$^{a}$ & \textbf{0.014}
      & 7.95/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='vp_x_100', step=0, condition='V10')
- id: t1.s0.vp_x_100.C10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPx 100 %, C10, mean across subjects
  unit: cm
  value: -7.1
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPx 100 %
    quote: '&$\mathrm{VPx_{100\%}}$ [\SI{\centi\meter}] & -2.8 & 4.5 & -4.0 & 4.6$^{a}$ & -7.1 & 5.1$^{a}$ & \textbf{0.014}
      & 7.95/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_x_100', step=0, condition='C10')
- id: t1.s0.vp_x_100.C10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPx 100 %, C10, s.d. across subjects
  unit: cm
  value: 5.1
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPx 100 %
    quote: '&$\mathrm{VPx_{100\%}}$ [\SI{\centi\meter}] & -2.8 & 4.5 & -4.0 & 4.6$^{a}$ & -7.1 & 5.1$^{a}$ & \textbf{0.014}
      & 7.95/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='vp_x_100', step=0, condition='C10')
- id: t1.s0.vp_x_100.p
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPx 100 %, rm-ANOVA p-value
  unit: '1'
  value: 0.014
  tolerance: 0.0005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPx 100 %
    quote: '&$\mathrm{VPx_{100\%}}$ [\SI{\centi\meter}] & -2.8 & 4.5 & -4.0 & 4.6$^{a}$ & -7.1 & 5.1$^{a}$ & \textbf{0.014}
      & 7.95/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'p_value', variable='vp_x_100', step=0, condition='V0')
- id: t1.s0.vp_x_100.F
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPx 100 %, rm-ANOVA F
  unit: '1'
  value: 7.95
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPx 100 %
    quote: '&$\mathrm{VPx_{100\%}}$ [\SI{\centi\meter}] & -2.8 & 4.5 & -4.0 & 4.6$^{a}$ & -7.1 & 5.1$^{a}$ & \textbf{0.014}
      & 7.95/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'F', variable='vp_x_100', step=0, condition='V0')
- id: t1.s0.vp_x_100.eta2
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPx 100 %, generalised eta squared
  unit: '1'
  value: 0.01
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPx 100 %
    quote: '&$\mathrm{VPx_{100\%}}$ [\SI{\centi\meter}] & -2.8 & 4.5 & -4.0 & 4.6$^{a}$ & -7.1 & 5.1$^{a}$ & \textbf{0.014}
      & 7.95/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'eta2_g', variable='vp_x_100', step=0, condition='V0')
- id: t1.s0.vp_x_90.V0.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPx 90 %, V0, mean across subjects
  unit: cm
  value: -2.6
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPx 90 %
    quote: '&$\mathrm{VPx_{90\%}}$ [\SI{\centi\meter}] & -2.6 & 4.6 & -4.3 & 4.7 & -7.0 & 5.0$^{a}$ & \textbf{0.018}
      & 7.17/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_x_90', step=0, condition='V0')
- id: t1.s0.vp_x_90.V0.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPx 90 %, V0, s.d. across subjects
  unit: cm
  value: 4.6
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPx 90 %
    quote: '&$\mathrm{VPx_{90\%}}$ [\SI{\centi\meter}] & -2.6 & 4.6 & -4.3 & 4.7 & -7.0 & 5.0$^{a}$ & \textbf{0.018}
      & 7.17/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='vp_x_90', step=0, condition='V0')
- id: t1.s0.vp_x_90.V10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPx 90 %, V10, mean across subjects
  unit: cm
  value: -4.3
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPx 90 %
    quote: '&$\mathrm{VPx_{90\%}}$ [\SI{\centi\meter}] & -2.6 & 4.6 & -4.3 & 4.7 & -7.0 & 5.0$^{a}$ & \textbf{0.018}
      & 7.17/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_x_90', step=0, condition='V10')
- id: t1.s0.vp_x_90.V10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPx 90 %, V10, s.d. across subjects
  unit: cm
  value: 4.7
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPx 90 %
    quote: '&$\mathrm{VPx_{90\%}}$ [\SI{\centi\meter}] & -2.6 & 4.6 & -4.3 & 4.7 & -7.0 & 5.0$^{a}$ & \textbf{0.018}
      & 7.17/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='vp_x_90', step=0, condition='V10')
- id: t1.s0.vp_x_90.C10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPx 90 %, C10, mean across subjects
  unit: cm
  value: -7.0
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPx 90 %
    quote: '&$\mathrm{VPx_{90\%}}$ [\SI{\centi\meter}] & -2.6 & 4.6 & -4.3 & 4.7 & -7.0 & 5.0$^{a}$ & \textbf{0.018}
      & 7.17/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_x_90', step=0, condition='C10')
- id: t1.s0.vp_x_90.C10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPx 90 %, C10, s.d. across subjects
  unit: cm
  value: 5.0
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPx 90 %
    quote: '&$\mathrm{VPx_{90\%}}$ [\SI{\centi\meter}] & -2.6 & 4.6 & -4.3 & 4.7 & -7.0 & 5.0$^{a}$ & \textbf{0.018}
      & 7.17/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='vp_x_90', step=0, condition='C10')
- id: t1.s0.vp_x_90.p
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPx 90 %, rm-ANOVA p-value
  unit: '1'
  value: 0.018
  tolerance: 0.0005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPx 90 %
    quote: '&$\mathrm{VPx_{90\%}}$ [\SI{\centi\meter}] & -2.6 & 4.6 & -4.3 & 4.7 & -7.0 & 5.0$^{a}$ & \textbf{0.018}
      & 7.17/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'p_value', variable='vp_x_90', step=0, condition='V0')
- id: t1.s0.vp_x_90.F
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPx 90 %, rm-ANOVA F
  unit: '1'
  value: 7.17
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPx 90 %
    quote: '&$\mathrm{VPx_{90\%}}$ [\SI{\centi\meter}] & -2.6 & 4.6 & -4.3 & 4.7 & -7.0 & 5.0$^{a}$ & \textbf{0.018}
      & 7.17/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'F', variable='vp_x_90', step=0, condition='V0')
- id: t1.s0.vp_x_90.eta2
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPx 90 %, generalised eta squared
  unit: '1'
  value: 0.01
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPx 90 %
    quote: '&$\mathrm{VPx_{90\%}}$ [\SI{\centi\meter}] & -2.6 & 4.6 & -4.3 & 4.7 & -7.0 & 5.0$^{a}$ & \textbf{0.018}
      & 7.17/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'eta2_g', variable='vp_x_90', step=0, condition='V0')
- id: t1.s0.vp_z_100.V0.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPz 100 %, V0, mean across subjects
  unit: cm
  value: -35.2
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPz 100 %
    quote: '&$\mathrm{VPz_{100\%}}$ [\SI{\centi\meter}] & -35.2 & 6.1 & -38.8 & 5.6$^{a}$ & -24.6 & 14.5 & \textbf{0.047}
      & 5.17/0.10'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_100', step=0, condition='V0')
- id: t1.s0.vp_z_100.V0.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPz 100 %, V0, s.d. across subjects
  unit: cm
  value: 6.1
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPz 100 %
    quote: '&$\mathrm{VPz_{100\%}}$ [\SI{\centi\meter}] & -35.2 & 6.1 & -38.8 & 5.6$^{a}$ & -24.6 & 14.5 & \textbf{0.047}
      & 5.17/0.10'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='vp_z_100', step=0, condition='V0')
- id: t1.s0.vp_z_100.V10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPz 100 %, V10, mean across subjects
  unit: cm
  value: -38.8
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPz 100 %
    quote: '&$\mathrm{VPz_{100\%}}$ [\SI{\centi\meter}] & -35.2 & 6.1 & -38.8 & 5.6$^{a}$ & -24.6 & 14.5 & \textbf{0.047}
      & 5.17/0.10'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_100', step=0, condition='V10')
- id: t1.s0.vp_z_100.V10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPz 100 %, V10, s.d. across subjects
  unit: cm
  value: 5.6
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPz 100 %
    quote: '&$\mathrm{VPz_{100\%}}$ [\SI{\centi\meter}] & -35.2 & 6.1 & -38.8 & 5.6$^{a}$ & -24.6 & 14.5 & \textbf{0.047}
      & 5.17/0.10'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='vp_z_100', step=0, condition='V10')
- id: t1.s0.vp_z_100.C10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPz 100 %, C10, mean across subjects
  unit: cm
  value: -24.6
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPz 100 %
    quote: '&$\mathrm{VPz_{100\%}}$ [\SI{\centi\meter}] & -35.2 & 6.1 & -38.8 & 5.6$^{a}$ & -24.6 & 14.5 & \textbf{0.047}
      & 5.17/0.10'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_100', step=0, condition='C10')
- id: t1.s0.vp_z_100.C10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPz 100 %, C10, s.d. across subjects
  unit: cm
  value: 14.5
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPz 100 %
    quote: '&$\mathrm{VPz_{100\%}}$ [\SI{\centi\meter}] & -35.2 & 6.1 & -38.8 & 5.6$^{a}$ & -24.6 & 14.5 & \textbf{0.047}
      & 5.17/0.10'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='vp_z_100', step=0, condition='C10')
- id: t1.s0.vp_z_100.p
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPz 100 %, rm-ANOVA p-value
  unit: '1'
  value: 0.047
  tolerance: 0.0005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPz 100 %
    quote: '&$\mathrm{VPz_{100\%}}$ [\SI{\centi\meter}] & -35.2 & 6.1 & -38.8 & 5.6$^{a}$ & -24.6 & 14.5 & \textbf{0.047}
      & 5.17/0.10'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'p_value', variable='vp_z_100', step=0, condition='V0')
- id: t1.s0.vp_z_100.F
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPz 100 %, rm-ANOVA F
  unit: '1'
  value: 5.17
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPz 100 %
    quote: '&$\mathrm{VPz_{100\%}}$ [\SI{\centi\meter}] & -35.2 & 6.1 & -38.8 & 5.6$^{a}$ & -24.6 & 14.5 & \textbf{0.047}
      & 5.17/0.10'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'F', variable='vp_z_100', step=0, condition='V0')
- id: t1.s0.vp_z_100.eta2
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPz 100 %, generalised eta squared
  unit: '1'
  value: 0.1
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPz 100 %
    quote: '&$\mathrm{VPz_{100\%}}$ [\SI{\centi\meter}] & -35.2 & 6.1 & -38.8 & 5.6$^{a}$ & -24.6 & 14.5 & \textbf{0.047}
      & 5.17/0.10'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'eta2_g', variable='vp_z_100', step=0, condition='V0')
- id: t1.s0.vp_z_90.V0.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPz 90 %, V0, mean across subjects
  unit: cm
  value: -35.0
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPz 90 %
    quote: '&$\mathrm{VPz_{90\%}}$ [\SI{\centi\meter}] & -35.0 & 6.3 & -37.6 & 5.7 & -24.0 & 16.4 & 0.074 & 4.04/0.10'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_90', step=0, condition='V0')
- id: t1.s0.vp_z_90.V0.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPz 90 %, V0, s.d. across subjects
  unit: cm
  value: 6.3
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPz 90 %
    quote: '&$\mathrm{VPz_{90\%}}$ [\SI{\centi\meter}] & -35.0 & 6.3 & -37.6 & 5.7 & -24.0 & 16.4 & 0.074 & 4.04/0.10'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='vp_z_90', step=0, condition='V0')
- id: t1.s0.vp_z_90.V10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPz 90 %, V10, mean across subjects
  unit: cm
  value: -37.6
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPz 90 %
    quote: '&$\mathrm{VPz_{90\%}}$ [\SI{\centi\meter}] & -35.0 & 6.3 & -37.6 & 5.7 & -24.0 & 16.4 & 0.074 & 4.04/0.10'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_90', step=0, condition='V10')
- id: t1.s0.vp_z_90.V10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPz 90 %, V10, s.d. across subjects
  unit: cm
  value: 5.7
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPz 90 %
    quote: '&$\mathrm{VPz_{90\%}}$ [\SI{\centi\meter}] & -35.0 & 6.3 & -37.6 & 5.7 & -24.0 & 16.4 & 0.074 & 4.04/0.10'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='vp_z_90', step=0, condition='V10')
- id: t1.s0.vp_z_90.C10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPz 90 %, C10, mean across subjects
  unit: cm
  value: -24.0
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPz 90 %
    quote: '&$\mathrm{VPz_{90\%}}$ [\SI{\centi\meter}] & -35.0 & 6.3 & -37.6 & 5.7 & -24.0 & 16.4 & 0.074 & 4.04/0.10'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_90', step=0, condition='C10')
- id: t1.s0.vp_z_90.C10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPz 90 %, C10, s.d. across subjects
  unit: cm
  value: 16.4
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPz 90 %
    quote: '&$\mathrm{VPz_{90\%}}$ [\SI{\centi\meter}] & -35.0 & 6.3 & -37.6 & 5.7 & -24.0 & 16.4 & 0.074 & 4.04/0.10'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='vp_z_90', step=0, condition='C10')
- id: t1.s0.vp_z_90.p
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPz 90 %, rm-ANOVA p-value
  unit: '1'
  value: 0.074
  tolerance: 0.0005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPz 90 %
    quote: '&$\mathrm{VPz_{90\%}}$ [\SI{\centi\meter}] & -35.0 & 6.3 & -37.6 & 5.7 & -24.0 & 16.4 & 0.074 & 4.04/0.10'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'p_value', variable='vp_z_90', step=0, condition='V0')
- id: t1.s0.vp_z_90.F
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPz 90 %, rm-ANOVA F
  unit: '1'
  value: 4.04
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPz 90 %
    quote: '&$\mathrm{VPz_{90\%}}$ [\SI{\centi\meter}] & -35.0 & 6.3 & -37.6 & 5.7 & -24.0 & 16.4 & 0.074 & 4.04/0.10'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'F', variable='vp_z_90', step=0, condition='V0')
- id: t1.s0.vp_z_90.eta2
  section: 3.1 Experimental results
  quantity: Table 1, step 0, VPz 90 %, generalised eta squared
  unit: '1'
  value: 0.1
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row VPz 90 %
    quote: '&$\mathrm{VPz_{90\%}}$ [\SI{\centi\meter}] & -35.0 & 6.3 & -37.6 & 5.7 & -24.0 & 16.4 & 0.074 & 4.04/0.10'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'eta2_g', variable='vp_z_90', step=0, condition='V0')
- id: t1.s0.r2_100.V0.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, R² 100 %, V0, mean across subjects
  unit: '%'
  value: 81.9
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row R² 100 %
    quote: '&$R_\mathrm{100\%}^{2}$ [\SI{\percent}\!] & 81.9 & 11.3 & 64.1 & 15.9$^{a}$ & 65.1 & 13.4 & \textbf{0.021}
      & 6.87/0.17'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='r2_100', step=0, condition='V0')
- id: t1.s0.r2_100.V0.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, R² 100 %, V0, s.d. across subjects
  unit: '%'
  value: 11.3
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row R² 100 %
    quote: '&$R_\mathrm{100\%}^{2}$ [\SI{\percent}\!] & 81.9 & 11.3 & 64.1 & 15.9$^{a}$ & 65.1 & 13.4 & \textbf{0.021}
      & 6.87/0.17'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='r2_100', step=0, condition='V0')
- id: t1.s0.r2_100.V10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, R² 100 %, V10, mean across subjects
  unit: '%'
  value: 64.1
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row R² 100 %
    quote: '&$R_\mathrm{100\%}^{2}$ [\SI{\percent}\!] & 81.9 & 11.3 & 64.1 & 15.9$^{a}$ & 65.1 & 13.4 & \textbf{0.021}
      & 6.87/0.17'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='r2_100', step=0, condition='V10')
- id: t1.s0.r2_100.V10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, R² 100 %, V10, s.d. across subjects
  unit: '%'
  value: 15.9
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row R² 100 %
    quote: '&$R_\mathrm{100\%}^{2}$ [\SI{\percent}\!] & 81.9 & 11.3 & 64.1 & 15.9$^{a}$ & 65.1 & 13.4 & \textbf{0.021}
      & 6.87/0.17'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='r2_100', step=0, condition='V10')
- id: t1.s0.r2_100.C10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, R² 100 %, C10, mean across subjects
  unit: '%'
  value: 65.1
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row R² 100 %
    quote: '&$R_\mathrm{100\%}^{2}$ [\SI{\percent}\!] & 81.9 & 11.3 & 64.1 & 15.9$^{a}$ & 65.1 & 13.4 & \textbf{0.021}
      & 6.87/0.17'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='r2_100', step=0, condition='C10')
- id: t1.s0.r2_100.C10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, R² 100 %, C10, s.d. across subjects
  unit: '%'
  value: 13.4
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row R² 100 %
    quote: '&$R_\mathrm{100\%}^{2}$ [\SI{\percent}\!] & 81.9 & 11.3 & 64.1 & 15.9$^{a}$ & 65.1 & 13.4 & \textbf{0.021}
      & 6.87/0.17'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='r2_100', step=0, condition='C10')
- id: t1.s0.r2_100.p
  section: 3.1 Experimental results
  quantity: Table 1, step 0, R² 100 %, rm-ANOVA p-value
  unit: '1'
  value: 0.021
  tolerance: 0.0005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row R² 100 %
    quote: '&$R_\mathrm{100\%}^{2}$ [\SI{\percent}\!] & 81.9 & 11.3 & 64.1 & 15.9$^{a}$ & 65.1 & 13.4 & \textbf{0.021}
      & 6.87/0.17'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'p_value', variable='r2_100', step=0, condition='V0')
- id: t1.s0.r2_100.F
  section: 3.1 Experimental results
  quantity: Table 1, step 0, R² 100 %, rm-ANOVA F
  unit: '1'
  value: 6.87
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row R² 100 %
    quote: '&$R_\mathrm{100\%}^{2}$ [\SI{\percent}\!] & 81.9 & 11.3 & 64.1 & 15.9$^{a}$ & 65.1 & 13.4 & \textbf{0.021}
      & 6.87/0.17'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'F', variable='r2_100', step=0, condition='V0')
- id: t1.s0.r2_100.eta2
  section: 3.1 Experimental results
  quantity: Table 1, step 0, R² 100 %, generalised eta squared
  unit: '1'
  value: 0.17
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row R² 100 %
    quote: '&$R_\mathrm{100\%}^{2}$ [\SI{\percent}\!] & 81.9 & 11.3 & 64.1 & 15.9$^{a}$ & 65.1 & 13.4 & \textbf{0.021}
      & 6.87/0.17'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'eta2_g', variable='r2_100', step=0, condition='V0')
- id: t1.s0.r2_90.V0.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, R² 90 %, V0, mean across subjects
  unit: '%'
  value: 92.0
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row R² 90 %
    quote: '&$R_\mathrm{90\%}^{2}$ [\SI{\percent}\!] & 92.0 & 2.1 & 83.0 & 5.9$^{a}$ & 69.4 & 8.7$^{a,b}$ & \textbf{0.000}
      & 70.13/0.13'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='r2_90', step=0, condition='V0')
- id: t1.s0.r2_90.V0.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, R² 90 %, V0, s.d. across subjects
  unit: '%'
  value: 2.1
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row R² 90 %
    quote: '&$R_\mathrm{90\%}^{2}$ [\SI{\percent}\!] & 92.0 & 2.1 & 83.0 & 5.9$^{a}$ & 69.4 & 8.7$^{a,b}$ & \textbf{0.000}
      & 70.13/0.13'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='r2_90', step=0, condition='V0')
- id: t1.s0.r2_90.V10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, R² 90 %, V10, mean across subjects
  unit: '%'
  value: 83.0
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row R² 90 %
    quote: '&$R_\mathrm{90\%}^{2}$ [\SI{\percent}\!] & 92.0 & 2.1 & 83.0 & 5.9$^{a}$ & 69.4 & 8.7$^{a,b}$ & \textbf{0.000}
      & 70.13/0.13'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='r2_90', step=0, condition='V10')
- id: t1.s0.r2_90.V10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, R² 90 %, V10, s.d. across subjects
  unit: '%'
  value: 5.9
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row R² 90 %
    quote: '&$R_\mathrm{90\%}^{2}$ [\SI{\percent}\!] & 92.0 & 2.1 & 83.0 & 5.9$^{a}$ & 69.4 & 8.7$^{a,b}$ & \textbf{0.000}
      & 70.13/0.13'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='r2_90', step=0, condition='V10')
- id: t1.s0.r2_90.C10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, R² 90 %, C10, mean across subjects
  unit: '%'
  value: 69.4
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row R² 90 %
    quote: '&$R_\mathrm{90\%}^{2}$ [\SI{\percent}\!] & 92.0 & 2.1 & 83.0 & 5.9$^{a}$ & 69.4 & 8.7$^{a,b}$ & \textbf{0.000}
      & 70.13/0.13'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='r2_90', step=0, condition='C10')
- id: t1.s0.r2_90.C10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, R² 90 %, C10, s.d. across subjects
  unit: '%'
  value: 8.7
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row R² 90 %
    quote: '&$R_\mathrm{90\%}^{2}$ [\SI{\percent}\!] & 92.0 & 2.1 & 83.0 & 5.9$^{a}$ & 69.4 & 8.7$^{a,b}$ & \textbf{0.000}
      & 70.13/0.13'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='r2_90', step=0, condition='C10')
- id: t1.s0.r2_90.p
  section: 3.1 Experimental results
  quantity: Table 1, step 0, R² 90 %, rm-ANOVA p-value
  unit: '1'
  value: 0.0
  tolerance: 0.0005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row R² 90 %
    quote: '&$R_\mathrm{90\%}^{2}$ [\SI{\percent}\!] & 92.0 & 2.1 & 83.0 & 5.9$^{a}$ & 69.4 & 8.7$^{a,b}$ & \textbf{0.000}
      & 70.13/0.13'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'p_value', variable='r2_90', step=0, condition='V0')
- id: t1.s0.r2_90.F
  section: 3.1 Experimental results
  quantity: Table 1, step 0, R² 90 %, rm-ANOVA F
  unit: '1'
  value: 70.13
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row R² 90 %
    quote: '&$R_\mathrm{90\%}^{2}$ [\SI{\percent}\!] & 92.0 & 2.1 & 83.0 & 5.9$^{a}$ & 69.4 & 8.7$^{a,b}$ & \textbf{0.000}
      & 70.13/0.13'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'F', variable='r2_90', step=0, condition='V0')
- id: t1.s0.r2_90.eta2
  section: 3.1 Experimental results
  quantity: Table 1, step 0, R² 90 %, generalised eta squared
  unit: '1'
  value: 0.13
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row R² 90 %
    quote: '&$R_\mathrm{90\%}^{2}$ [\SI{\percent}\!] & 92.0 & 2.1 & 83.0 & 5.9$^{a}$ & 69.4 & 8.7$^{a,b}$ & \textbf{0.000}
      & 70.13/0.13'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'eta2_g', variable='r2_90', step=0, condition='V0')
- id: t1.s0.impulse_brake_x.V0.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, braking impulse x, V0, mean across subjects
  unit: '1'
  value: -0.1
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row braking impulse x
    quote: '&$\vec{p}_\mathrm{brake,x}$ & -0.10 & 0.02 & -0.11 & 0.03 & -0.04 & 0.02$^{a,b}$ & \textbf{0.000} &
      40.27/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_brake_x', step=0, condition='V0')
- id: t1.s0.impulse_brake_x.V0.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, braking impulse x, V0, s.d. across subjects
  unit: '1'
  value: 0.02
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row braking impulse x
    quote: '&$\vec{p}_\mathrm{brake,x}$ & -0.10 & 0.02 & -0.11 & 0.03 & -0.04 & 0.02$^{a,b}$ & \textbf{0.000} &
      40.27/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='impulse_brake_x', step=0, condition='V0')
- id: t1.s0.impulse_brake_x.V10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, braking impulse x, V10, mean across subjects
  unit: '1'
  value: -0.11
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row braking impulse x
    quote: '&$\vec{p}_\mathrm{brake,x}$ & -0.10 & 0.02 & -0.11 & 0.03 & -0.04 & 0.02$^{a,b}$ & \textbf{0.000} &
      40.27/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_brake_x', step=0, condition='V10')
- id: t1.s0.impulse_brake_x.V10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, braking impulse x, V10, s.d. across subjects
  unit: '1'
  value: 0.03
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row braking impulse x
    quote: '&$\vec{p}_\mathrm{brake,x}$ & -0.10 & 0.02 & -0.11 & 0.03 & -0.04 & 0.02$^{a,b}$ & \textbf{0.000} &
      40.27/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='impulse_brake_x', step=0, condition='V10')
- id: t1.s0.impulse_brake_x.C10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, braking impulse x, C10, mean across subjects
  unit: '1'
  value: -0.04
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row braking impulse x
    quote: '&$\vec{p}_\mathrm{brake,x}$ & -0.10 & 0.02 & -0.11 & 0.03 & -0.04 & 0.02$^{a,b}$ & \textbf{0.000} &
      40.27/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_brake_x', step=0, condition='C10')
- id: t1.s0.impulse_brake_x.C10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, braking impulse x, C10, s.d. across subjects
  unit: '1'
  value: 0.02
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row braking impulse x
    quote: '&$\vec{p}_\mathrm{brake,x}$ & -0.10 & 0.02 & -0.11 & 0.03 & -0.04 & 0.02$^{a,b}$ & \textbf{0.000} &
      40.27/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='impulse_brake_x', step=0, condition='C10')
- id: t1.s0.impulse_brake_x.p
  section: 3.1 Experimental results
  quantity: Table 1, step 0, braking impulse x, rm-ANOVA p-value
  unit: '1'
  value: 0.0
  tolerance: 0.0005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row braking impulse x
    quote: '&$\vec{p}_\mathrm{brake,x}$ & -0.10 & 0.02 & -0.11 & 0.03 & -0.04 & 0.02$^{a,b}$ & \textbf{0.000} &
      40.27/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'p_value', variable='impulse_brake_x', step=0, condition='V0')
- id: t1.s0.impulse_brake_x.F
  section: 3.1 Experimental results
  quantity: Table 1, step 0, braking impulse x, rm-ANOVA F
  unit: '1'
  value: 40.27
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row braking impulse x
    quote: '&$\vec{p}_\mathrm{brake,x}$ & -0.10 & 0.02 & -0.11 & 0.03 & -0.04 & 0.02$^{a,b}$ & \textbf{0.000} &
      40.27/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'F', variable='impulse_brake_x', step=0, condition='V0')
- id: t1.s0.impulse_brake_x.eta2
  section: 3.1 Experimental results
  quantity: Table 1, step 0, braking impulse x, generalised eta squared
  unit: '1'
  value: 0.01
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row braking impulse x
    quote: '&$\vec{p}_\mathrm{brake,x}$ & -0.10 & 0.02 & -0.11 & 0.03 & -0.04 & 0.02$^{a,b}$ & \textbf{0.000} &
      40.27/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'eta2_g', variable='impulse_brake_x', step=0, condition='V0')
- id: t1.s0.impulse_brake_z.V0.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, braking impulse z, V0, mean across subjects
  unit: '1'
  value: 0.69
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row braking impulse z
    quote: '&$\vec{p}_\mathrm{brake,z}$ & 0.69 & 0.08 & 0.83 & 0.12$^{a}$ & 0.63 & 0.12$^{b}$ & \textbf{0.000} &
      20.92/0.10'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_brake_z', step=0, condition='V0')
- id: t1.s0.impulse_brake_z.V0.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, braking impulse z, V0, s.d. across subjects
  unit: '1'
  value: 0.08
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row braking impulse z
    quote: '&$\vec{p}_\mathrm{brake,z}$ & 0.69 & 0.08 & 0.83 & 0.12$^{a}$ & 0.63 & 0.12$^{b}$ & \textbf{0.000} &
      20.92/0.10'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='impulse_brake_z', step=0, condition='V0')
- id: t1.s0.impulse_brake_z.V10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, braking impulse z, V10, mean across subjects
  unit: '1'
  value: 0.83
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row braking impulse z
    quote: '&$\vec{p}_\mathrm{brake,z}$ & 0.69 & 0.08 & 0.83 & 0.12$^{a}$ & 0.63 & 0.12$^{b}$ & \textbf{0.000} &
      20.92/0.10'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_brake_z', step=0, condition='V10')
- id: t1.s0.impulse_brake_z.V10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, braking impulse z, V10, s.d. across subjects
  unit: '1'
  value: 0.12
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row braking impulse z
    quote: '&$\vec{p}_\mathrm{brake,z}$ & 0.69 & 0.08 & 0.83 & 0.12$^{a}$ & 0.63 & 0.12$^{b}$ & \textbf{0.000} &
      20.92/0.10'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='impulse_brake_z', step=0, condition='V10')
- id: t1.s0.impulse_brake_z.C10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, braking impulse z, C10, mean across subjects
  unit: '1'
  value: 0.63
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row braking impulse z
    quote: '&$\vec{p}_\mathrm{brake,z}$ & 0.69 & 0.08 & 0.83 & 0.12$^{a}$ & 0.63 & 0.12$^{b}$ & \textbf{0.000} &
      20.92/0.10'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_brake_z', step=0, condition='C10')
- id: t1.s0.impulse_brake_z.C10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, braking impulse z, C10, s.d. across subjects
  unit: '1'
  value: 0.12
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row braking impulse z
    quote: '&$\vec{p}_\mathrm{brake,z}$ & 0.69 & 0.08 & 0.83 & 0.12$^{a}$ & 0.63 & 0.12$^{b}$ & \textbf{0.000} &
      20.92/0.10'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='impulse_brake_z', step=0, condition='C10')
- id: t1.s0.impulse_brake_z.p
  section: 3.1 Experimental results
  quantity: Table 1, step 0, braking impulse z, rm-ANOVA p-value
  unit: '1'
  value: 0.0
  tolerance: 0.0005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row braking impulse z
    quote: '&$\vec{p}_\mathrm{brake,z}$ & 0.69 & 0.08 & 0.83 & 0.12$^{a}$ & 0.63 & 0.12$^{b}$ & \textbf{0.000} &
      20.92/0.10'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'p_value', variable='impulse_brake_z', step=0, condition='V0')
- id: t1.s0.impulse_brake_z.F
  section: 3.1 Experimental results
  quantity: Table 1, step 0, braking impulse z, rm-ANOVA F
  unit: '1'
  value: 20.92
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row braking impulse z
    quote: '&$\vec{p}_\mathrm{brake,z}$ & 0.69 & 0.08 & 0.83 & 0.12$^{a}$ & 0.63 & 0.12$^{b}$ & \textbf{0.000} &
      20.92/0.10'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'F', variable='impulse_brake_z', step=0, condition='V0')
- id: t1.s0.impulse_brake_z.eta2
  section: 3.1 Experimental results
  quantity: Table 1, step 0, braking impulse z, generalised eta squared
  unit: '1'
  value: 0.1
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row braking impulse z
    quote: '&$\vec{p}_\mathrm{brake,z}$ & 0.69 & 0.08 & 0.83 & 0.12$^{a}$ & 0.63 & 0.12$^{b}$ & \textbf{0.000} &
      20.92/0.10'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'eta2_g', variable='impulse_brake_z', step=0, condition='V0')
- id: t1.s0.impulse_prop_x.V0.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, propulsion impulse x, V0, mean across subjects
  unit: '1'
  value: 0.09
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row propulsion impulse x
    quote: '&$\vec{p}_\mathrm{prop,x}$ & 0.09 & 0.02 & 0.09 & 0.01 & 0.06 & 0.01$^{a,b}$ & \textbf{0.000} & 14.26/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_prop_x', step=0, condition='V0')
- id: t1.s0.impulse_prop_x.V0.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, propulsion impulse x, V0, s.d. across subjects
  unit: '1'
  value: 0.02
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row propulsion impulse x
    quote: '&$\vec{p}_\mathrm{prop,x}$ & 0.09 & 0.02 & 0.09 & 0.01 & 0.06 & 0.01$^{a,b}$ & \textbf{0.000} & 14.26/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='impulse_prop_x', step=0, condition='V0')
- id: t1.s0.impulse_prop_x.V10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, propulsion impulse x, V10, mean across subjects
  unit: '1'
  value: 0.09
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row propulsion impulse x
    quote: '&$\vec{p}_\mathrm{prop,x}$ & 0.09 & 0.02 & 0.09 & 0.01 & 0.06 & 0.01$^{a,b}$ & \textbf{0.000} & 14.26/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_prop_x', step=0, condition='V10')
- id: t1.s0.impulse_prop_x.V10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, propulsion impulse x, V10, s.d. across subjects
  unit: '1'
  value: 0.01
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row propulsion impulse x
    quote: '&$\vec{p}_\mathrm{prop,x}$ & 0.09 & 0.02 & 0.09 & 0.01 & 0.06 & 0.01$^{a,b}$ & \textbf{0.000} & 14.26/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='impulse_prop_x', step=0, condition='V10')
- id: t1.s0.impulse_prop_x.C10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, propulsion impulse x, C10, mean across subjects
  unit: '1'
  value: 0.06
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row propulsion impulse x
    quote: '&$\vec{p}_\mathrm{prop,x}$ & 0.09 & 0.02 & 0.09 & 0.01 & 0.06 & 0.01$^{a,b}$ & \textbf{0.000} & 14.26/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_prop_x', step=0, condition='C10')
- id: t1.s0.impulse_prop_x.C10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, propulsion impulse x, C10, s.d. across subjects
  unit: '1'
  value: 0.01
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row propulsion impulse x
    quote: '&$\vec{p}_\mathrm{prop,x}$ & 0.09 & 0.02 & 0.09 & 0.01 & 0.06 & 0.01$^{a,b}$ & \textbf{0.000} & 14.26/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='impulse_prop_x', step=0, condition='C10')
- id: t1.s0.impulse_prop_x.p
  section: 3.1 Experimental results
  quantity: Table 1, step 0, propulsion impulse x, rm-ANOVA p-value
  unit: '1'
  value: 0.0
  tolerance: 0.0005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row propulsion impulse x
    quote: '&$\vec{p}_\mathrm{prop,x}$ & 0.09 & 0.02 & 0.09 & 0.01 & 0.06 & 0.01$^{a,b}$ & \textbf{0.000} & 14.26/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'p_value', variable='impulse_prop_x', step=0, condition='V0')
- id: t1.s0.impulse_prop_x.F
  section: 3.1 Experimental results
  quantity: Table 1, step 0, propulsion impulse x, rm-ANOVA F
  unit: '1'
  value: 14.26
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row propulsion impulse x
    quote: '&$\vec{p}_\mathrm{prop,x}$ & 0.09 & 0.02 & 0.09 & 0.01 & 0.06 & 0.01$^{a,b}$ & \textbf{0.000} & 14.26/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'F', variable='impulse_prop_x', step=0, condition='V0')
- id: t1.s0.impulse_prop_x.eta2
  section: 3.1 Experimental results
  quantity: Table 1, step 0, propulsion impulse x, generalised eta squared
  unit: '1'
  value: 0.0
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row propulsion impulse x
    quote: '&$\vec{p}_\mathrm{prop,x}$ & 0.09 & 0.02 & 0.09 & 0.01 & 0.06 & 0.01$^{a,b}$ & \textbf{0.000} & 14.26/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'eta2_g', variable='impulse_prop_x', step=0, condition='V0')
- id: t1.s0.impulse_prop_z.V0.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, propulsion impulse z, V0, mean across subjects
  unit: '1'
  value: 0.46
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row propulsion impulse z
    quote: '&$\vec{p}_\mathrm{prop,z}$ & 0.46 & 0.08 & 0.48 & 0.05 & 0.45 & 0.06 & 0.309 & 1.19/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_prop_z', step=0, condition='V0')
- id: t1.s0.impulse_prop_z.V0.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, propulsion impulse z, V0, s.d. across subjects
  unit: '1'
  value: 0.08
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row propulsion impulse z
    quote: '&$\vec{p}_\mathrm{prop,z}$ & 0.46 & 0.08 & 0.48 & 0.05 & 0.45 & 0.06 & 0.309 & 1.19/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='impulse_prop_z', step=0, condition='V0')
- id: t1.s0.impulse_prop_z.V10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, propulsion impulse z, V10, mean across subjects
  unit: '1'
  value: 0.48
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row propulsion impulse z
    quote: '&$\vec{p}_\mathrm{prop,z}$ & 0.46 & 0.08 & 0.48 & 0.05 & 0.45 & 0.06 & 0.309 & 1.19/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_prop_z', step=0, condition='V10')
- id: t1.s0.impulse_prop_z.V10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, propulsion impulse z, V10, s.d. across subjects
  unit: '1'
  value: 0.05
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row propulsion impulse z
    quote: '&$\vec{p}_\mathrm{prop,z}$ & 0.46 & 0.08 & 0.48 & 0.05 & 0.45 & 0.06 & 0.309 & 1.19/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='impulse_prop_z', step=0, condition='V10')
- id: t1.s0.impulse_prop_z.C10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, propulsion impulse z, C10, mean across subjects
  unit: '1'
  value: 0.45
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row propulsion impulse z
    quote: '&$\vec{p}_\mathrm{prop,z}$ & 0.46 & 0.08 & 0.48 & 0.05 & 0.45 & 0.06 & 0.309 & 1.19/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_prop_z', step=0, condition='C10')
- id: t1.s0.impulse_prop_z.C10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, propulsion impulse z, C10, s.d. across subjects
  unit: '1'
  value: 0.06
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row propulsion impulse z
    quote: '&$\vec{p}_\mathrm{prop,z}$ & 0.46 & 0.08 & 0.48 & 0.05 & 0.45 & 0.06 & 0.309 & 1.19/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='impulse_prop_z', step=0, condition='C10')
- id: t1.s0.impulse_prop_z.p
  section: 3.1 Experimental results
  quantity: Table 1, step 0, propulsion impulse z, rm-ANOVA p-value
  unit: '1'
  value: 0.309
  tolerance: 0.0005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row propulsion impulse z
    quote: '&$\vec{p}_\mathrm{prop,z}$ & 0.46 & 0.08 & 0.48 & 0.05 & 0.45 & 0.06 & 0.309 & 1.19/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'p_value', variable='impulse_prop_z', step=0, condition='V0')
- id: t1.s0.impulse_prop_z.F
  section: 3.1 Experimental results
  quantity: Table 1, step 0, propulsion impulse z, rm-ANOVA F
  unit: '1'
  value: 1.19
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row propulsion impulse z
    quote: '&$\vec{p}_\mathrm{prop,z}$ & 0.46 & 0.08 & 0.48 & 0.05 & 0.45 & 0.06 & 0.309 & 1.19/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'F', variable='impulse_prop_z', step=0, condition='V0')
- id: t1.s0.impulse_prop_z.eta2
  section: 3.1 Experimental results
  quantity: Table 1, step 0, propulsion impulse z, generalised eta squared
  unit: '1'
  value: 0.01
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row propulsion impulse z
    quote: '&$\vec{p}_\mathrm{prop,z}$ & 0.46 & 0.08 & 0.48 & 0.05 & 0.45 & 0.06 & 0.309 & 1.19/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'eta2_g', variable='impulse_prop_z', step=0, condition='V0')
- id: t1.s0.velocity.V0.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, velocity, V0, mean across subjects
  unit: m/s
  value: 4.9
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row velocity
    quote: '&velocity [\SI{}{\meter\per\second}] & 4.9 & 0.5 & 4.9 & 0.5 & 5.1 & 0.4 & 0.148 & 2.13/0.11'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='velocity', step=0, condition='V0')
- id: t1.s0.velocity.V0.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, velocity, V0, s.d. across subjects
  unit: m/s
  value: 0.5
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row velocity
    quote: '&velocity [\SI{}{\meter\per\second}] & 4.9 & 0.5 & 4.9 & 0.5 & 5.1 & 0.4 & 0.148 & 2.13/0.11'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='velocity', step=0, condition='V0')
- id: t1.s0.velocity.V10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, velocity, V10, mean across subjects
  unit: m/s
  value: 4.9
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row velocity
    quote: '&velocity [\SI{}{\meter\per\second}] & 4.9 & 0.5 & 4.9 & 0.5 & 5.1 & 0.4 & 0.148 & 2.13/0.11'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='velocity', step=0, condition='V10')
- id: t1.s0.velocity.V10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, velocity, V10, s.d. across subjects
  unit: m/s
  value: 0.5
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row velocity
    quote: '&velocity [\SI{}{\meter\per\second}] & 4.9 & 0.5 & 4.9 & 0.5 & 5.1 & 0.4 & 0.148 & 2.13/0.11'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='velocity', step=0, condition='V10')
- id: t1.s0.velocity.C10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, velocity, C10, mean across subjects
  unit: m/s
  value: 5.1
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row velocity
    quote: '&velocity [\SI{}{\meter\per\second}] & 4.9 & 0.5 & 4.9 & 0.5 & 5.1 & 0.4 & 0.148 & 2.13/0.11'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='velocity', step=0, condition='C10')
- id: t1.s0.velocity.C10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, velocity, C10, s.d. across subjects
  unit: m/s
  value: 0.4
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row velocity
    quote: '&velocity [\SI{}{\meter\per\second}] & 4.9 & 0.5 & 4.9 & 0.5 & 5.1 & 0.4 & 0.148 & 2.13/0.11'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='velocity', step=0, condition='C10')
- id: t1.s0.velocity.p
  section: 3.1 Experimental results
  quantity: Table 1, step 0, velocity, rm-ANOVA p-value
  unit: '1'
  value: 0.148
  tolerance: 0.0005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row velocity
    quote: '&velocity [\SI{}{\meter\per\second}] & 4.9 & 0.5 & 4.9 & 0.5 & 5.1 & 0.4 & 0.148 & 2.13/0.11'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'p_value', variable='velocity', step=0, condition='V0')
- id: t1.s0.velocity.F
  section: 3.1 Experimental results
  quantity: Table 1, step 0, velocity, rm-ANOVA F
  unit: '1'
  value: 2.13
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row velocity
    quote: '&velocity [\SI{}{\meter\per\second}] & 4.9 & 0.5 & 4.9 & 0.5 & 5.1 & 0.4 & 0.148 & 2.13/0.11'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'F', variable='velocity', step=0, condition='V0')
- id: t1.s0.velocity.eta2
  section: 3.1 Experimental results
  quantity: Table 1, step 0, velocity, generalised eta squared
  unit: '1'
  value: 0.11
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row velocity
    quote: '&velocity [\SI{}{\meter\per\second}] & 4.9 & 0.5 & 4.9 & 0.5 & 5.1 & 0.4 & 0.148 & 2.13/0.11'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'eta2_g', variable='velocity', step=0, condition='V0')
- id: t1.s0.stance_time.V0.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, stance time, V0, mean across subjects
  unit: s
  value: 0.18
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row stance time
    quote: '&stance time [\SI{\second}] & 0.18 & 0.02 & 0.17 & 0.02$^{a}$ & 0.14 & 0.01$^{a,b}$ & \textbf{0.000}
      & 62.67/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='stance_time', step=0, condition='V0')
- id: t1.s0.stance_time.V0.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, stance time, V0, s.d. across subjects
  unit: s
  value: 0.02
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row stance time
    quote: '&stance time [\SI{\second}] & 0.18 & 0.02 & 0.17 & 0.02$^{a}$ & 0.14 & 0.01$^{a,b}$ & \textbf{0.000}
      & 62.67/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='stance_time', step=0, condition='V0')
- id: t1.s0.stance_time.V10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, stance time, V10, mean across subjects
  unit: s
  value: 0.17
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row stance time
    quote: '&stance time [\SI{\second}] & 0.18 & 0.02 & 0.17 & 0.02$^{a}$ & 0.14 & 0.01$^{a,b}$ & \textbf{0.000}
      & 62.67/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='stance_time', step=0, condition='V10')
- id: t1.s0.stance_time.V10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, stance time, V10, s.d. across subjects
  unit: s
  value: 0.02
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row stance time
    quote: '&stance time [\SI{\second}] & 0.18 & 0.02 & 0.17 & 0.02$^{a}$ & 0.14 & 0.01$^{a,b}$ & \textbf{0.000}
      & 62.67/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='stance_time', step=0, condition='V10')
- id: t1.s0.stance_time.C10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, stance time, C10, mean across subjects
  unit: s
  value: 0.14
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row stance time
    quote: '&stance time [\SI{\second}] & 0.18 & 0.02 & 0.17 & 0.02$^{a}$ & 0.14 & 0.01$^{a,b}$ & \textbf{0.000}
      & 62.67/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='stance_time', step=0, condition='C10')
- id: t1.s0.stance_time.C10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, stance time, C10, s.d. across subjects
  unit: s
  value: 0.01
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row stance time
    quote: '&stance time [\SI{\second}] & 0.18 & 0.02 & 0.17 & 0.02$^{a}$ & 0.14 & 0.01$^{a,b}$ & \textbf{0.000}
      & 62.67/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='stance_time', step=0, condition='C10')
- id: t1.s0.stance_time.p
  section: 3.1 Experimental results
  quantity: Table 1, step 0, stance time, rm-ANOVA p-value
  unit: '1'
  value: 0.0
  tolerance: 0.0005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row stance time
    quote: '&stance time [\SI{\second}] & 0.18 & 0.02 & 0.17 & 0.02$^{a}$ & 0.14 & 0.01$^{a,b}$ & \textbf{0.000}
      & 62.67/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'p_value', variable='stance_time', step=0, condition='V0')
- id: t1.s0.stance_time.F
  section: 3.1 Experimental results
  quantity: Table 1, step 0, stance time, rm-ANOVA F
  unit: '1'
  value: 62.67
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row stance time
    quote: '&stance time [\SI{\second}] & 0.18 & 0.02 & 0.17 & 0.02$^{a}$ & 0.14 & 0.01$^{a,b}$ & \textbf{0.000}
      & 62.67/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'F', variable='stance_time', step=0, condition='V0')
- id: t1.s0.stance_time.eta2
  section: 3.1 Experimental results
  quantity: Table 1, step 0, stance time, generalised eta squared
  unit: '1'
  value: 0.0
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row stance time
    quote: '&stance time [\SI{\second}] & 0.18 & 0.02 & 0.17 & 0.02$^{a}$ & 0.14 & 0.01$^{a,b}$ & \textbf{0.000}
      & 62.67/0.00'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'eta2_g', variable='stance_time', step=0, condition='V0')
- id: t1.s0.duty_factor.V0.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, duty factor, V0, mean across subjects
  unit: '%'
  value: 26.7
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row duty factor
    quote: '&duty factor [\SI{\percent}\!] & 26.7 & 2.0 & 24.8 & 1.6$^{a}$ & 22.4 & 1.5$^{a,b}$ & \textbf{0.008}
      & 37.20/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='duty_factor', step=0, condition='V0')
- id: t1.s0.duty_factor.V0.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, duty factor, V0, s.d. across subjects
  unit: '%'
  value: 2.0
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row duty factor
    quote: '&duty factor [\SI{\percent}\!] & 26.7 & 2.0 & 24.8 & 1.6$^{a}$ & 22.4 & 1.5$^{a,b}$ & \textbf{0.008}
      & 37.20/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='duty_factor', step=0, condition='V0')
- id: t1.s0.duty_factor.V10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, duty factor, V10, mean across subjects
  unit: '%'
  value: 24.8
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row duty factor
    quote: '&duty factor [\SI{\percent}\!] & 26.7 & 2.0 & 24.8 & 1.6$^{a}$ & 22.4 & 1.5$^{a,b}$ & \textbf{0.008}
      & 37.20/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='duty_factor', step=0, condition='V10')
- id: t1.s0.duty_factor.V10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, duty factor, V10, s.d. across subjects
  unit: '%'
  value: 1.6
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row duty factor
    quote: '&duty factor [\SI{\percent}\!] & 26.7 & 2.0 & 24.8 & 1.6$^{a}$ & 22.4 & 1.5$^{a,b}$ & \textbf{0.008}
      & 37.20/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='duty_factor', step=0, condition='V10')
- id: t1.s0.duty_factor.C10.mean
  section: 3.1 Experimental results
  quantity: Table 1, step 0, duty factor, C10, mean across subjects
  unit: '%'
  value: 22.4
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row duty factor
    quote: '&duty factor [\SI{\percent}\!] & 26.7 & 2.0 & 24.8 & 1.6$^{a}$ & 22.4 & 1.5$^{a,b}$ & \textbf{0.008}
      & 37.20/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='duty_factor', step=0, condition='C10')
- id: t1.s0.duty_factor.C10.sd
  section: 3.1 Experimental results
  quantity: Table 1, step 0, duty factor, C10, s.d. across subjects
  unit: '%'
  value: 1.5
  tolerance: 0.05
  source:
    where: Table 1 (tab:VP_statistical), step 0, row duty factor
    quote: '&duty factor [\SI{\percent}\!] & 26.7 & 2.0 & 24.8 & 1.6$^{a}$ & 22.4 & 1.5$^{a,b}$ & \textbf{0.008}
      & 37.20/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='duty_factor', step=0, condition='C10')
- id: t1.s0.duty_factor.p
  section: 3.1 Experimental results
  quantity: Table 1, step 0, duty factor, rm-ANOVA p-value
  unit: '1'
  value: 0.008
  tolerance: 0.0005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row duty factor
    quote: '&duty factor [\SI{\percent}\!] & 26.7 & 2.0 & 24.8 & 1.6$^{a}$ & 22.4 & 1.5$^{a,b}$ & \textbf{0.008}
      & 37.20/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'p_value', variable='duty_factor', step=0, condition='V0')
- id: t1.s0.duty_factor.F
  section: 3.1 Experimental results
  quantity: Table 1, step 0, duty factor, rm-ANOVA F
  unit: '1'
  value: 37.2
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row duty factor
    quote: '&duty factor [\SI{\percent}\!] & 26.7 & 2.0 & 24.8 & 1.6$^{a}$ & 22.4 & 1.5$^{a,b}$ & \textbf{0.008}
      & 37.20/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'F', variable='duty_factor', step=0, condition='V0')
- id: t1.s0.duty_factor.eta2
  section: 3.1 Experimental results
  quantity: Table 1, step 0, duty factor, generalised eta squared
  unit: '1'
  value: 0.01
  tolerance: 0.005
  source:
    where: Table 1 (tab:VP_statistical), step 0, row duty factor
    quote: '&duty factor [\SI{\percent}\!] & 26.7 & 2.0 & 24.8 & 1.6$^{a}$ & 22.4 & 1.5$^{a,b}$ & \textbf{0.008}
      & 37.20/0.01'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'eta2_g', variable='duty_factor', step=0, condition='V0')
- id: m.exp.n_subjects
  section: 2.1 Experimental methods
  quantity: number of subjects
  unit: '1'
  value: 10.0
  tolerance: 0.5
  source:
    where: 2.1 Experimental methods
    quote: ten physically active volunteers
  data: experiment
  outputs:
  - results/exp/trial_counts.csv
  expr: len(cells('results/exp/trial_counts.csv', 'n_listed', condition='V0'))
- id: m.exp.trials_per_subject.V0
  section: 2.1 Experimental methods
  quantity: trials per subject, V0
  unit: '1'
  value: 15.0
  tolerance: 0.5
  source:
    where: 2.1 Experimental methods (R² definition)
    quote: The number of trials is equal to 30 for visible conditions (15 for V0 and 15 for V10) and 20 for the
      camouflaged conditions (12 for C0 and 8 for C10).
  data: experiment
  outputs:
  - results/exp/trial_counts.csv
  expr: mean(cells('results/exp/trial_counts.csv', 'n_used', condition='V0'))
- id: m.exp.trials_per_subject.V10
  section: 2.1 Experimental methods
  quantity: trials per subject, V10
  unit: '1'
  value: 15.0
  tolerance: 0.5
  source:
    where: 2.1 Experimental methods (R² definition)
    quote: The number of trials is equal to 30 for visible conditions (15 for V0 and 15 for V10) and 20 for the
      camouflaged conditions (12 for C0 and 8 for C10).
  data: experiment
  outputs:
  - results/exp/trial_counts.csv
  expr: mean(cells('results/exp/trial_counts.csv', 'n_used', condition='V10'))
- id: m.exp.trials_per_subject.C0
  section: 2.1 Experimental methods
  quantity: trials per subject, C0
  unit: '1'
  value: 12.0
  tolerance: 0.5
  source:
    where: 2.1 Experimental methods (R² definition)
    quote: The number of trials is equal to 30 for visible conditions (15 for V0 and 15 for V10) and 20 for the
      camouflaged conditions (12 for C0 and 8 for C10).
  data: experiment
  outputs:
  - results/exp/trial_counts.csv
  expr: mean(cells('results/exp/trial_counts.csv', 'n_used', condition='C0'))
- id: m.exp.trials_per_subject.C10
  section: 2.1 Experimental methods
  quantity: trials per subject, C10
  unit: '1'
  value: 8.0
  tolerance: 0.5
  source:
    where: 2.1 Experimental methods (R² definition)
    quote: The number of trials is equal to 30 for visible conditions (15 for V0 and 15 for V10) and 20 for the
      camouflaged conditions (12 for C0 and 8 for C10).
  data: experiment
  outputs:
  - results/exp/trial_counts.csv
  expr: mean(cells('results/exp/trial_counts.csv', 'n_used', condition='C10'))
- id: m.exp.velocity.mean
  section: 2.1 Experimental methods
  quantity: self-selected running velocity, mean of the conditions
  unit: m/s
  value: 4.9
  tolerance: 0.05
  source:
    where: 2.1 Experimental methods
    quote: run at their self-selected velocity (4.9 ± 0.5 m/s, Table 1)
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: mean([cell('results/tables/table1_vp_statistics.csv', 'mean', variable='velocity', step=0, condition='V0'),
    cell('results/tables/table1_vp_statistics.csv', 'mean', variable='velocity', step=0, condition='V10'), cell('results/tables/table1_vp_statistics.csv',
    'mean', variable='velocity', step=0, condition='C10')])
- id: m.sim.mass
  section: 2.2 Simulation methods
  quantity: model mass
  unit: kg
  value: 80.0
  tolerance: 0.5
  source:
    where: 2.2 Simulation methods
    quote: The model parameters are selected to match a 80 kg human with 1 m leg length
  data: parameter
  outputs:
  - results/sim/base_gait.nc
  expr: float(ncjson('results/sim/base_gait.nc', 'model_parameters', 'mass_kg'))
- id: m.sim.leg_length
  section: 2.2 Simulation methods
  quantity: model leg length
  unit: m
  value: 1.0
  tolerance: 0.5
  source:
    where: 2.2 Simulation methods
    quote: The model parameters are selected to match a 80 kg human with 1 m leg length
  data: parameter
  outputs:
  - results/sim/base_gait.nc
  expr: float(ncjson('results/sim/base_gait.nc', 'model_parameters', 'leg_length_m'))
- id: m.sim.damping_c
  section: 2.2 Simulation methods
  quantity: leg damping coefficient c
  unit: kN s/m
  value: 680.0
  tolerance: 0.5
  source:
    where: 2.2 Simulation methods
    quote: The damping coefficient is set to c = 680 kN s/m to match the trunk angular excursion of 4.5 deg
  data: parameter
  outputs:
  - results/sim/base_gait.nc
  expr: float(nc('results/sim/base_gait.nc', 'damping_n_s_per_m2')) / 1000.0
  explanation: 'c = 680 reading: the damper force is c·l̇·(l − l0), so c has units N s m⁻²; read literally, 680
    kN s/m gives damper forces of tens of kN and no running gait. vprun uses c = 680 N s m⁻² (0.68 in the paper''s
    kN units), which matches the trunk excursion without further tuning.'
- id: m.sim.trunk_excursion_target
  section: 2.2 Simulation methods
  quantity: trunk angular excursion of the base gait
  unit: deg
  value: 4.5
  tolerance: 0.05
  source:
    where: 2.2 Simulation methods
    quote: to match the trunk angular excursion of 4.5 deg reported in [Heitcamp, Schache, Thorstensson]
  data: simulation
  outputs:
  - results/sim/base_gait.nc
  expr: float(nc('results/sim/base_gait.nc', 'trunk_excursion_deg'))
- id: m.sim.speed
  section: 2.2 Simulation methods
  quantity: forward speed of the base gait
  unit: m/s
  value: 5.0
  tolerance: 0.5
  source:
    where: 2.2 Simulation methods
    quote: The forward speed and VP radius are set to 5 m/s and -30 cm respectively
  data: simulation
  outputs:
  - results/sim/base_gait.nc
  expr: float(nc('results/sim/base_gait.nc', 'speed_m_per_s'))
- id: m.sim.r_vp
  section: 2.2 Simulation methods
  quantity: 'VP radius (negative: below the CoM)'
  unit: cm
  value: -30.0
  tolerance: 0.5
  source:
    where: 2.2 Simulation methods
    quote: The forward speed and VP radius are set to 5 m/s and -30 cm respectively
  data: simulation
  outputs:
  - results/sim/base_gait.nc
  expr: -100.0 * float(nc('results/sim/base_gait.nc', 'r_vp_m'))
- id: m.sim.dz.1
  section: 2.2 Simulation methods
  quantity: step-down height number 1
  unit: cm
  value: -10.0
  tolerance: 0.5
  source:
    where: 2.2 Simulation methods
    quote: we introduce step-down perturbations of Δz = [-10, -20, -30, -40 cm] in step 0
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  expr: 100.0 * float(np.sort(nc('results/sim/stepdown.nc', 'dz'))[::-1][0])
- id: m.sim.dz.2
  section: 2.2 Simulation methods
  quantity: step-down height number 2
  unit: cm
  value: -20.0
  tolerance: 0.5
  source:
    where: 2.2 Simulation methods
    quote: we introduce step-down perturbations of Δz = [-10, -20, -30, -40 cm] in step 0
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  expr: 100.0 * float(np.sort(nc('results/sim/stepdown.nc', 'dz'))[::-1][1])
- id: m.sim.dz.3
  section: 2.2 Simulation methods
  quantity: step-down height number 3
  unit: cm
  value: -30.0
  tolerance: 0.5
  source:
    where: 2.2 Simulation methods
    quote: we introduce step-down perturbations of Δz = [-10, -20, -30, -40 cm] in step 0
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  expr: 100.0 * float(np.sort(nc('results/sim/stepdown.nc', 'dz'))[::-1][2])
- id: m.sim.dz.4
  section: 2.2 Simulation methods
  quantity: step-down height number 4
  unit: cm
  value: -40.0
  tolerance: 0.5
  source:
    where: 2.2 Simulation methods
    quote: we introduce step-down perturbations of Δz = [-10, -20, -30, -40 cm] in step 0
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  expr: 100.0 * float(np.sort(nc('results/sim/stepdown.nc', 'dz'))[::-1][3])
- id: m.sim.n_steps
  section: 2.2 Simulation methods
  quantity: steps per simulated gait
  unit: '1'
  value: 100.0
  tolerance: 0.5
  source:
    where: 3.2 Simulation results (figure 7 footnote)
    quote: A single gait involves 100 successful steps.
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  expr: len(nc('results/sim/stepdown.nc', 'step')) - 1
  explanation: simulation.stepdown.n_steps of this configuration (the test configuration runs 20 steps; the default
    100)
- id: r.exp.vp_below_com.p
  section: 3.1 Experimental results
  quantity: largest Šidák-corrected p of the one-sample t-tests VPz < 0 (steps -1, 0; both datasets)
  unit: '1'
  high: 0.001
  tolerance: 0.0
  source:
    where: 3.1 Experimental results
    quote: The VP was in step -1 (pre-perturbed) and step 0 (perturbed) below the CoM (p<0.001)
  data: experiment
  outputs:
  - results/exp/stats_vp_ttest_vs_zero.csv
  expr: max(cells('results/exp/stats_vp_ttest_vs_zero.csv', 'p_sidak', coordinate='z'))
- id: r.exp.vpz.lowest
  section: 3.1 Experimental results
  quantity: lowest mean VPz of Table 1
  unit: cm
  value: -38.8
  tolerance: 0.05
  source:
    where: 3.1 Experimental results
    quote: and between -38.8 ± 5.6 cm and -24.0 ± 16.4 cm
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: min([cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_100', step=-1, condition='V0'),
    cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_100', step=-1, condition='V10'), cell('results/tables/table1_vp_statistics.csv',
    'mean', variable='vp_z_100', step=-1, condition='C10'), cell('results/tables/table1_vp_statistics.csv', 'mean',
    variable='vp_z_100', step=0, condition='V0'), cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_100',
    step=0, condition='V10'), cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_100', step=0,
    condition='C10'), cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_90', step=-1, condition='V0'),
    cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_90', step=-1, condition='V10'), cell('results/tables/table1_vp_statistics.csv',
    'mean', variable='vp_z_90', step=-1, condition='C10'), cell('results/tables/table1_vp_statistics.csv', 'mean',
    variable='vp_z_90', step=0, condition='V0'), cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_90',
    step=0, condition='V10'), cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_90', step=0,
    condition='C10')])
- id: r.exp.vpz.highest
  section: 3.1 Experimental results
  quantity: highest mean VPz of Table 1
  unit: cm
  value: -24.0
  tolerance: 0.05
  source:
    where: 3.1 Experimental results
    quote: and between -38.8 ± 5.6 cm and -24.0 ± 16.4 cm
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: max([cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_100', step=-1, condition='V0'),
    cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_100', step=-1, condition='V10'), cell('results/tables/table1_vp_statistics.csv',
    'mean', variable='vp_z_100', step=-1, condition='C10'), cell('results/tables/table1_vp_statistics.csv', 'mean',
    variable='vp_z_100', step=0, condition='V0'), cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_100',
    step=0, condition='V10'), cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_100', step=0,
    condition='C10'), cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_90', step=-1, condition='V0'),
    cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_90', step=-1, condition='V10'), cell('results/tables/table1_vp_statistics.csv',
    'mean', variable='vp_z_90', step=-1, condition='C10'), cell('results/tables/table1_vp_statistics.csv', 'mean',
    variable='vp_z_90', step=0, condition='V0'), cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_90',
    step=0, condition='V10'), cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_90', step=0,
    condition='C10')])
- id: r.exp.vpz.lowest.sd
  section: 3.1 Experimental results
  quantity: s.d. of the lowest VPz (V10, step 0, 100 %)
  unit: cm
  value: 5.6
  tolerance: 0.05
  source:
    where: 3.1 Experimental results
    quote: and between -38.8 ± 5.6 cm and -24.0 ± 16.4 cm
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='vp_z_100', step=0, condition='V10')
- id: r.exp.vpz.highest.sd
  section: 3.1 Experimental results
  quantity: s.d. of the highest VPz (C10, step 0, 90 %)
  unit: cm
  value: 16.4
  tolerance: 0.05
  source:
    where: 3.1 Experimental results
    quote: and between -38.8 ± 5.6 cm and -24.0 ± 16.4 cm
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='vp_z_90', step=0, condition='C10')
- id: r.exp.sm1.vpz
  section: 3.1 Experimental results
  quantity: VPz of step -1, mean of the conditions (90 %)
  unit: cm
  value: -31.0
  tolerance: 0.05
  source:
    where: 3.1 Experimental results
    quote: For step -1, there were no differences between the ground conditions in the vertical VP position VPz
      (-31.0 cm) and the R² (88.7 %)
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: mean([cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_90', step=-1, condition='V0'),
    cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_90', step=-1, condition='V10'), cell('results/tables/table1_vp_statistics.csv',
    'mean', variable='vp_z_90', step=-1, condition='C10')])
- id: r.exp.sm1.r2
  section: 3.1 Experimental results
  quantity: R² of step -1, mean of the conditions (90 %)
  unit: '%'
  value: 88.7
  tolerance: 0.05
  source:
    where: 3.1 Experimental results
    quote: For step -1, there were no differences between the ground conditions in the vertical VP position VPz
      (-31.0 cm) and the R² (88.7 %)
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: mean([cell('results/tables/table1_vp_statistics.csv', 'mean', variable='r2_90', step=-1, condition='V0'),
    cell('results/tables/table1_vp_statistics.csv', 'mean', variable='r2_90', step=-1, condition='V10'), cell('results/tables/table1_vp_statistics.csv',
    'mean', variable='r2_90', step=-1, condition='C10')])
- id: r.exp.sm1.vpx_shift.V10
  section: 3.1 Experimental results
  quantity: VPx of step -1, V10 more posterior than V0 (mean of both datasets)
  unit: cm
  value: 5.5
  tolerance: 0.05
  source:
    where: 3.1 Experimental results
    quote: the horizontal VP position VPx was 5.5 cm (V10) and 5.7 cm (C10) more posterior in the drop conditions
      than in the level condition (p<0.001)
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: mean([cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_x_100', step=-1, condition='V0')
    - cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_x_100', step=-1, condition='V10'), cell('results/tables/table1_vp_statistics.csv',
    'mean', variable='vp_x_90', step=-1, condition='V0') - cell('results/tables/table1_vp_statistics.csv', 'mean',
    variable='vp_x_90', step=-1, condition='V10')])
- id: r.exp.sm1.vpx_shift.V10.p
  section: 3.1 Experimental results
  quantity: post hoc p, VPx step -1, V0 vs V10 (larger of both datasets)
  unit: '1'
  high: 0.001
  tolerance: 0.0
  source:
    where: 3.1 Experimental results
    quote: more posterior in the drop conditions than in the level condition (p<0.001)
  data: experiment
  outputs:
  - results/exp/stats_posthoc_sidak.csv
  expr: max([max(cells('results/exp/stats_posthoc_sidak.csv', 'p_sidak', variable='vp_x_100', step=-1, A='V0', B='V10')),
    max(cells('results/exp/stats_posthoc_sidak.csv', 'p_sidak', variable='vp_x_90', step=-1, A='V0', B='V10'))])
- id: r.exp.sm1.vpx_shift.C10
  section: 3.1 Experimental results
  quantity: VPx of step -1, C10 more posterior than V0 (mean of both datasets)
  unit: cm
  value: 5.7
  tolerance: 0.05
  source:
    where: 3.1 Experimental results
    quote: the horizontal VP position VPx was 5.5 cm (V10) and 5.7 cm (C10) more posterior in the drop conditions
      than in the level condition (p<0.001)
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: mean([cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_x_100', step=-1, condition='V0')
    - cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_x_100', step=-1, condition='C10'), cell('results/tables/table1_vp_statistics.csv',
    'mean', variable='vp_x_90', step=-1, condition='V0') - cell('results/tables/table1_vp_statistics.csv', 'mean',
    variable='vp_x_90', step=-1, condition='C10')])
- id: r.exp.sm1.vpx_shift.C10.p
  section: 3.1 Experimental results
  quantity: post hoc p, VPx step -1, V0 vs C10 (larger of both datasets)
  unit: '1'
  high: 0.001
  tolerance: 0.0
  source:
    where: 3.1 Experimental results
    quote: more posterior in the drop conditions than in the level condition (p<0.001)
  data: experiment
  outputs:
  - results/exp/stats_posthoc_sidak.csv
  expr: max([max(cells('results/exp/stats_posthoc_sidak.csv', 'p_sidak', variable='vp_x_100', step=-1, A='C10',
    B='V0')), max(cells('results/exp/stats_posthoc_sidak.csv', 'p_sidak', variable='vp_x_90', step=-1, A='C10',
    B='V0'))])
- id: r.exp.s0.vpx_shift.C10
  section: 3.1 Experimental results
  quantity: VPx of step 0, C10 more posterior than V0 (90 %)
  unit: cm
  value: 4.4
  tolerance: 0.05
  source:
    where: 3.1 Experimental results
    quote: At step 0, VPx was 4.4 cm more posterior in C10 compared to V0 (p<0.028)
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_x_90', step=0, condition='V0') - cell('results/tables/table1_vp_statistics.csv',
    'mean', variable='vp_x_90', step=0, condition='C10')
- id: r.exp.s0.vpx_shift.C10.p
  section: 3.1 Experimental results
  quantity: post hoc p, VPx step 0, V0 vs C10 (larger of both datasets)
  unit: '1'
  high: 0.028
  tolerance: 0.0
  source:
    where: 3.1 Experimental results
    quote: At step 0, VPx was 4.4 cm more posterior in C10 compared to V0 (p<0.028)
  data: experiment
  outputs:
  - results/exp/stats_posthoc_sidak.csv
  expr: max([max(cells('results/exp/stats_posthoc_sidak.csv', 'p_sidak', variable='vp_x_100', step=0, A='C10', B='V0')),
    max(cells('results/exp/stats_posthoc_sidak.csv', 'p_sidak', variable='vp_x_90', step=0, A='C10', B='V0'))])
- id: r.exp.s0.vpx_shift.V10
  section: 3.1 Experimental results
  quantity: VPx of step 0, V10 more posterior than V0 (100 %)
  unit: cm
  value: 0.8
  tolerance: 0.05
  source:
    where: 3.1 Experimental results
    quote: and for the 100% dataset 0.8 cm more posterior in V10 than in V0 (p=0.038; Table 1)
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_x_100', step=0, condition='V0') - cell('results/tables/table1_vp_statistics.csv',
    'mean', variable='vp_x_100', step=0, condition='V10')
  explanation: the paper's own Table 1 gives -2.8 (V0) and -4.0 (V10), a 1.2 cm difference
- id: r.exp.s0.vpx_shift.V10.p
  section: 3.1 Experimental results
  quantity: post hoc p, VPx 100 % step 0, V0 vs V10
  unit: '1'
  value: 0.038
  tolerance: 0.0005
  source:
    where: 3.1 Experimental results
    quote: and for the 100% dataset 0.8 cm more posterior in V10 than in V0 (p=0.038; Table 1)
  data: experiment
  outputs:
  - results/exp/stats_posthoc_sidak.csv
  expr: max(cells('results/exp/stats_posthoc_sidak.csv', 'p_sidak', variable='vp_x_100', step=0, A='V0', B='V10'))
- id: r.exp.s0.vpz_shift.V10
  section: 3.1 Experimental results
  quantity: VPz 100 % of step 0, V10 lower than V0
  unit: cm
  value: 3.6
  tolerance: 0.05
  source:
    where: 3.1 Experimental results
    quote: There were only differences in VPz for the 100% dataset, it was 3.6 cm lower in V10 compared to V0 (p=0.029).
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_100', step=0, condition='V0') - cell('results/tables/table1_vp_statistics.csv',
    'mean', variable='vp_z_100', step=0, condition='V10')
- id: r.exp.s0.vpz_shift.V10.p
  section: 3.1 Experimental results
  quantity: post hoc p, VPz 100 % step 0, V0 vs V10
  unit: '1'
  value: 0.029
  tolerance: 0.0005
  source:
    where: 3.1 Experimental results
    quote: it was 3.6 cm lower in V10 compared to V0 (p=0.029)
  data: experiment
  outputs:
  - results/exp/stats_posthoc_sidak.csv
  expr: max(cells('results/exp/stats_posthoc_sidak.csv', 'p_sidak', variable='vp_z_100', step=0, A='V0', B='V10'))
- id: r.exp.s0.r2.largest
  section: 3.1 Experimental results
  quantity: largest R² of step 0
  unit: '%'
  value: 92.0
  tolerance: 0.05
  source:
    where: 3.1 Experimental results
    quote: R² has the largest value for V0 (92.0 ± 2.1%; 90% dataset) and the smallest one for C10 (64.1 ± 8.7%;
      100% dataset)
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: max([cell('results/tables/table1_vp_statistics.csv', 'mean', variable='r2_100', step=0, condition='V0'),
    cell('results/tables/table1_vp_statistics.csv', 'mean', variable='r2_100', step=0, condition='V10'), cell('results/tables/table1_vp_statistics.csv',
    'mean', variable='r2_100', step=0, condition='C10'), cell('results/tables/table1_vp_statistics.csv', 'mean',
    variable='r2_90', step=0, condition='V0'), cell('results/tables/table1_vp_statistics.csv', 'mean', variable='r2_90',
    step=0, condition='V10'), cell('results/tables/table1_vp_statistics.csv', 'mean', variable='r2_90', step=0,
    condition='C10')])
- id: r.exp.s0.r2.largest.sd
  section: 3.1 Experimental results
  quantity: s.d. of R² 90 %, V0, step 0
  unit: '%'
  value: 2.1
  tolerance: 0.05
  source:
    where: 3.1 Experimental results
    quote: R² has the largest value for V0 (92.0 ± 2.1%; 90% dataset)
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='r2_90', step=0, condition='V0')
- id: r.exp.s0.r2.smallest
  section: 3.1 Experimental results
  quantity: smallest R² of step 0
  unit: '%'
  value: 64.1
  tolerance: 0.05
  source:
    where: 3.1 Experimental results
    quote: and the smallest one for C10 (64.1 ± 8.7%; 100% dataset)
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: min([cell('results/tables/table1_vp_statistics.csv', 'mean', variable='r2_100', step=0, condition='V0'),
    cell('results/tables/table1_vp_statistics.csv', 'mean', variable='r2_100', step=0, condition='V10'), cell('results/tables/table1_vp_statistics.csv',
    'mean', variable='r2_100', step=0, condition='C10'), cell('results/tables/table1_vp_statistics.csv', 'mean',
    variable='r2_90', step=0, condition='V0'), cell('results/tables/table1_vp_statistics.csv', 'mean', variable='r2_90',
    step=0, condition='V10'), cell('results/tables/table1_vp_statistics.csv', 'mean', variable='r2_90', step=0,
    condition='C10')])
  explanation: in the paper's own Table 1 the smallest R² (64.1 ± 15.9) is V10's; C10 100 % is 65.1 ± 13.4 and 8.7
    is the s.d. of C10 90 %
- id: r.exp.s0.r2.smallest.sd
  section: 3.1 Experimental results
  quantity: s.d. of R² 90 %, C10, step 0 (the 8.7 of the sentence)
  unit: '%'
  value: 8.7
  tolerance: 0.05
  source:
    where: 3.1 Experimental results
    quote: and the smallest one for C10 (64.1 ± 8.7%; 100% dataset)
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='r2_90', step=0, condition='C10')
- id: r.exp.s0.brake_z.V0_V10.p
  section: 3.1 Experimental results
  quantity: post hoc p, vertical braking impulse step 0, V0 vs V10
  unit: '1'
  value: 0.008
  tolerance: 0.0005
  source:
    where: 3.1 Experimental results
    quote: The vertical braking impulse was higher in V10 than in V0 (p=0.008) and in C10 (p<0.001).
  data: experiment
  outputs:
  - results/exp/stats_posthoc_sidak.csv
  expr: max(cells('results/exp/stats_posthoc_sidak.csv', 'p_sidak', variable='impulse_brake_z', step=0, A='V0',
    B='V10'))
- id: r.exp.s0.brake_z.V10_C10.p
  section: 3.1 Experimental results
  quantity: post hoc p, vertical braking impulse step 0, V10 vs C10
  unit: '1'
  high: 0.001
  tolerance: 0.0
  source:
    where: 3.1 Experimental results
    quote: The vertical braking impulse was higher in V10 than in V0 (p=0.008) and in C10 (p<0.001).
  data: experiment
  outputs:
  - results/exp/stats_posthoc_sidak.csv
  expr: max(cells('results/exp/stats_posthoc_sidak.csv', 'p_sidak', variable='impulse_brake_z', step=0, A='C10',
    B='V10'))
- id: r.exp.s0.peak_grf_z.V0
  section: 3.1 Experimental results
  quantity: peak vertical GRF of step 0, V0 (mean curve)
  unit: BW
  value: 2.9
  tolerance: 0.05
  source:
    where: 3.1 Experimental results
    quote: We observe 2.9 BW peak vertical GRFs in V0, which yield to a vertical braking impulse of 0.69.
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='peak_grf_z_bw', experiment_condition='V0',
    model_step=-1)
  figures:
  - exp_grf_mean
- id: r.exp.s0.brake_z.V0
  section: 3.1 Experimental results
  quantity: vertical braking impulse of step 0, V0
  unit: '1'
  value: 0.69
  tolerance: 0.005
  source:
    where: 3.1 Experimental results
    quote: '... which yield to a vertical braking impulse of 0.69'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_brake_z', step=0, condition='V0')
- id: r.exp.s0.peak_grf_z.V10
  section: 3.1 Experimental results
  quantity: peak vertical GRF of step 0, V10 (mean curve)
  unit: BW
  value: 3.4
  tolerance: 0.05
  source:
    where: 3.1 Experimental results
    quote: In V10, the peak vertical GRFs were at 3.4 BW with a braking impulse of 0.83.
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='peak_grf_z_bw', experiment_condition='V10',
    model_step=0)
  figures:
  - exp_grf_mean
- id: r.exp.s0.brake_z.V10
  section: 3.1 Experimental results
  quantity: vertical braking impulse of step 0, V10
  unit: '1'
  value: 0.83
  tolerance: 0.005
  source:
    where: 3.1 Experimental results
    quote: '... which yield to a vertical braking impulse of 0.83'
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_brake_z', step=0, condition='V10')
- id: r.exp.s0.peak_grf_z.C10
  section: 3.1 Experimental results
  quantity: peak vertical GRF of step 0, C10 (mean curve)
  unit: BW
  value: 3.9
  tolerance: 0.05
  source:
    where: 3.1 Experimental results
    quote: In C10, the peak was the highest with 3.9 BW, but here, the peak is overlapping with the impact peak
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='peak_grf_z_bw', experiment_condition='C10',
    model_step=0)
  figures:
  - exp_grf_mean
- id: r.exp.s0.brake_z.C10
  section: 3.1 Experimental results
  quantity: vertical braking impulse of step 0, C10
  unit: '1'
  value: 0.63
  tolerance: 0.005
  source:
    where: 3.1 Experimental results
    quote: Because of the shorter stance time in C10 (Table 1), the braking impulse of 0.63 does not differ from
      the value of V0
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_brake_z', step=0, condition='C10')
- id: r.exp.s0.horizontal_impulses.C10.p
  section: 3.1 Experimental results
  quantity: largest post hoc p, horizontal impulses step 0, C10 vs V0 / V10
  unit: '1'
  high: 0.004
  tolerance: 0.0
  source:
    where: 3.1 Experimental results
    quote: The amounts of the horizontal braking and propulsion impulses were lower in C10 than in the visible conditions
      (p≤0.004).
  data: experiment
  outputs:
  - results/exp/stats_posthoc_sidak.csv
  expr: max([max(cells('results/exp/stats_posthoc_sidak.csv', 'p_sidak', variable='impulse_brake_x', step=0, A='C10',
    B='V0')), max(cells('results/exp/stats_posthoc_sidak.csv', 'p_sidak', variable='impulse_brake_x', step=0, A='C10',
    B='V10')), max(cells('results/exp/stats_posthoc_sidak.csv', 'p_sidak', variable='impulse_prop_x', step=0, A='C10',
    B='V0')), max(cells('results/exp/stats_posthoc_sidak.csv', 'p_sidak', variable='impulse_prop_x', step=0, A='C10',
    B='V10'))])
- id: r.exp.s0.net_horizontal_impulse.V0
  section: 3.1 Experimental results
  quantity: sum of horizontal braking and propulsion impulses, step 0, V0
  unit: '1'
  value: 0.0
  tolerance: 0.05
  source:
    where: 3.1 Experimental results
    quote: The sum of the horizontal braking and propulsion impulses of step 0 is in all ground conditions around
      zero.
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_brake_x', step=0, condition='V0')
    + cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_prop_x', step=0, condition='V0')
- id: r.exp.s0.net_horizontal_impulse.V10
  section: 3.1 Experimental results
  quantity: sum of horizontal braking and propulsion impulses, step 0, V10
  unit: '1'
  value: 0.0
  tolerance: 0.05
  source:
    where: 3.1 Experimental results
    quote: The sum of the horizontal braking and propulsion impulses of step 0 is in all ground conditions around
      zero.
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_brake_x', step=0, condition='V10')
    + cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_prop_x', step=0, condition='V10')
- id: r.exp.s0.net_horizontal_impulse.C10
  section: 3.1 Experimental results
  quantity: sum of horizontal braking and propulsion impulses, step 0, C10
  unit: '1'
  value: 0.0
  tolerance: 0.05
  source:
    where: 3.1 Experimental results
    quote: The sum of the horizontal braking and propulsion impulses of step 0 is in all ground conditions around
      zero.
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_brake_x', step=0, condition='C10')
    + cell('results/tables/table1_vp_statistics.csv', 'mean', variable='impulse_prop_x', step=0, condition='C10')
- id: r.exp.s0.com_height_td.drop_vs_V0
  section: 3.1 Experimental results
  quantity: CoM height above the CoP at touch-down of step 0, drop conditions (mean of V10, C10) minus V0
  unit: cm
  value: 3.5
  tolerance: 0.05
  source:
    where: 3.1 Experimental results
    quote: The vertical CoM position relative to the CoP at the touch-down of step 0 is 3.5 cm higher in the drop
      conditions compared to V0 (p<0.001) with 104.9 ± 5.2 cm
  data: experiment
  outputs:
  - results/exp/table1_per_subject.csv
  expr: mean([mean(cells('results/exp/table1_per_subject.csv', 'value', variable='com_height_td', step=0, condition='V10')),
    mean(cells('results/exp/table1_per_subject.csv', 'value', variable='com_height_td', step=0, condition='C10'))])
    - mean(cells('results/exp/table1_per_subject.csv', 'value', variable='com_height_td', step=0, condition='V0'))
- id: r.exp.s0.com_height_td.drop
  section: 3.1 Experimental results
  quantity: CoM height above the CoP at touch-down of step 0, drop conditions (mean of V10 and C10)
  unit: cm
  value: 104.9
  tolerance: 0.05
  source:
    where: 3.1 Experimental results
    quote: 3.5 cm higher in the drop conditions compared to V0 (p<0.001) with 104.9 ± 5.2 cm
  data: experiment
  outputs:
  - results/exp/table1_per_subject.csv
  expr: mean([mean(cells('results/exp/table1_per_subject.csv', 'value', variable='com_height_td', step=0, condition='V10')),
    mean(cells('results/exp/table1_per_subject.csv', 'value', variable='com_height_td', step=0, condition='C10'))])
  explanation: the sentence does not say whose mean 104.9 cm is; read as the drop conditions'
- id: r.exp.s0.com_height_td.C10_vs_V10
  section: 3.1 Experimental results
  quantity: CoM height at touch-down of step 0, C10 minus V10
  unit: cm
  value: 1.0
  tolerance: 0.5
  source:
    where: 3.1 Experimental results
    quote: and 1 cm higher in C10 than in V10 (p=0.019)
  data: experiment
  outputs:
  - results/exp/table1_per_subject.csv
  expr: mean(cells('results/exp/table1_per_subject.csv', 'value', variable='com_height_td', step=0, condition='C10'))
    - mean(cells('results/exp/table1_per_subject.csv', 'value', variable='com_height_td', step=0, condition='V10'))
- id: r.exp.s0.com_height_td.C10_vs_V10.p
  section: 3.1 Experimental results
  quantity: post hoc p, CoM height at touch-down, V10 vs C10
  unit: '1'
  value: 0.019
  tolerance: 0.0005
  source:
    where: 3.1 Experimental results
    quote: and 1 cm higher in C10 than in V10 (p=0.019)
  data: experiment
  outputs:
  - results/exp/stats_posthoc_sidak.csv
  expr: max(cells('results/exp/stats_posthoc_sidak.csv', 'p_sidak', variable='com_height_td', step=0, A='C10', B='V10'))
- id: r.exp.s0.com_height_td.drop_vs_V0.p
  section: 3.1 Experimental results
  quantity: largest post hoc p, CoM height at touch-down, V0 vs V10 / C10
  unit: '1'
  high: 0.001
  tolerance: 0.0
  source:
    where: 3.1 Experimental results
    quote: 3.5 cm higher in the drop conditions compared to V0 (p<0.001)
  data: experiment
  outputs:
  - results/exp/stats_posthoc_sidak.csv
  expr: max([max(cells('results/exp/stats_posthoc_sidak.csv', 'p_sidak', variable='com_height_td', step=0, A='V0',
    B='V10')), max(cells('results/exp/stats_posthoc_sidak.csv', 'p_sidak', variable='com_height_td', step=0, A='C10',
    B='V0'))])
- id: r.exp.s0.velocity.V0
  section: 3.1 Experimental results
  quantity: forward running velocity at step 0, V0, within 5.0 ± 0.5 m/s
  unit: m/s
  low: 4.5
  high: 5.5
  tolerance: 0.0
  source:
    where: 3.1 Experimental results
    quote: The forward running velocity measured at step 0 does not vary between the experiments V0, V10 and C10,
      and is within the range of 5.0 ± 0.5 m/s.
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='velocity', step=0, condition='V0')
- id: r.exp.s0.velocity.V10
  section: 3.1 Experimental results
  quantity: forward running velocity at step 0, V10, within 5.0 ± 0.5 m/s
  unit: m/s
  low: 4.5
  high: 5.5
  tolerance: 0.0
  source:
    where: 3.1 Experimental results
    quote: The forward running velocity measured at step 0 does not vary between the experiments V0, V10 and C10,
      and is within the range of 5.0 ± 0.5 m/s.
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='velocity', step=0, condition='V10')
- id: r.exp.s0.velocity.C10
  section: 3.1 Experimental results
  quantity: forward running velocity at step 0, C10, within 5.0 ± 0.5 m/s
  unit: m/s
  low: 4.5
  high: 5.5
  tolerance: 0.0
  source:
    where: 3.1 Experimental results
    quote: The forward running velocity measured at step 0 does not vary between the experiments V0, V10 and C10,
      and is within the range of 5.0 ± 0.5 m/s.
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='velocity', step=0, condition='C10')
- id: r.exp.s0.stance_time.V0_V10.p
  section: 3.1 Experimental results
  quantity: post hoc p, stance time step 0, V0 vs V10
  unit: '1'
  value: 0.029
  tolerance: 0.0005
  source:
    where: 3.1 Experimental results
    quote: The stance time gets shorter (p=0.029) and the duty factor lower (p<0.001) when running down the visible
      drop
  data: experiment
  outputs:
  - results/exp/stats_posthoc_sidak.csv
  expr: max(cells('results/exp/stats_posthoc_sidak.csv', 'p_sidak', variable='stance_time', step=0, A='V0', B='V10'))
- id: r.exp.s0.duty_factor.V0_V10.p
  section: 3.1 Experimental results
  quantity: post hoc p, duty factor step 0, V0 vs V10
  unit: '1'
  high: 0.001
  tolerance: 0.0
  source:
    where: 3.1 Experimental results
    quote: The stance time gets shorter (p=0.029) and the duty factor lower (p<0.001) when running down the visible
      drop
  data: experiment
  outputs:
  - results/exp/stats_posthoc_sidak.csv
  expr: max(cells('results/exp/stats_posthoc_sidak.csv', 'p_sidak', variable='duty_factor', step=0, A='V0', B='V10'))
- id: r.exp.s0.camouflaged.p
  section: 3.1 Experimental results
  quantity: largest post hoc p, stance time and duty factor step 0, C10 vs V10
  unit: '1'
  high: 0.006
  tolerance: 0.0
  source:
    where: 3.1 Experimental results
    quote: and even shorter and lower when the drop is camouflaged (p<0.006)
  data: experiment
  outputs:
  - results/exp/stats_posthoc_sidak.csv
  expr: max([max(cells('results/exp/stats_posthoc_sidak.csv', 'p_sidak', variable='stance_time', step=0, A='C10',
    B='V10')), max(cells('results/exp/stats_posthoc_sidak.csv', 'p_sidak', variable='duty_factor', step=0, A='C10',
    B='V10'))])
- id: fig5.duty_factor.V0.mean
  section: 3.1 Experimental results
  quantity: duty factor of step 0, V0, mean (figure 5 caption)
  unit: '%'
  value: 26.7
  tolerance: 0.05
  source:
    where: Figure 5 caption
    quote: The duty factor of the V0 condition is 26.7 ± 2.0 %, whereas it is 24.8 ± 1.6 % for the V10 condition
      and 22.4 ± 1.5 % for the C10 condition.
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='duty_factor', step=0, condition='V0')
  figures:
  - exp_grf_mean
- id: fig5.duty_factor.V0.sd
  section: 3.1 Experimental results
  quantity: duty factor of step 0, V0, s.d. (figure 5 caption)
  unit: '%'
  value: 2.0
  tolerance: 0.05
  source:
    where: Figure 5 caption
    quote: The duty factor of the V0 condition is 26.7 ± 2.0 %, whereas it is 24.8 ± 1.6 % for the V10 condition
      and 22.4 ± 1.5 % for the C10 condition.
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='duty_factor', step=0, condition='V0')
  figures:
  - exp_grf_mean
- id: fig5.duty_factor.V10.mean
  section: 3.1 Experimental results
  quantity: duty factor of step 0, V10, mean (figure 5 caption)
  unit: '%'
  value: 24.8
  tolerance: 0.05
  source:
    where: Figure 5 caption
    quote: The duty factor of the V0 condition is 26.7 ± 2.0 %, whereas it is 24.8 ± 1.6 % for the V10 condition
      and 22.4 ± 1.5 % for the C10 condition.
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='duty_factor', step=0, condition='V10')
  figures:
  - exp_grf_mean
- id: fig5.duty_factor.V10.sd
  section: 3.1 Experimental results
  quantity: duty factor of step 0, V10, s.d. (figure 5 caption)
  unit: '%'
  value: 1.6
  tolerance: 0.05
  source:
    where: Figure 5 caption
    quote: The duty factor of the V0 condition is 26.7 ± 2.0 %, whereas it is 24.8 ± 1.6 % for the V10 condition
      and 22.4 ± 1.5 % for the C10 condition.
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='duty_factor', step=0, condition='V10')
  figures:
  - exp_grf_mean
- id: fig5.duty_factor.C10.mean
  section: 3.1 Experimental results
  quantity: duty factor of step 0, C10, mean (figure 5 caption)
  unit: '%'
  value: 22.4
  tolerance: 0.05
  source:
    where: Figure 5 caption
    quote: The duty factor of the V0 condition is 26.7 ± 2.0 %, whereas it is 24.8 ± 1.6 % for the V10 condition
      and 22.4 ± 1.5 % for the C10 condition.
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='duty_factor', step=0, condition='C10')
  figures:
  - exp_grf_mean
- id: fig5.duty_factor.C10.sd
  section: 3.1 Experimental results
  quantity: duty factor of step 0, C10, s.d. (figure 5 caption)
  unit: '%'
  value: 1.5
  tolerance: 0.05
  source:
    where: Figure 5 caption
    quote: The duty factor of the V0 condition is 26.7 ± 2.0 %, whereas it is 24.8 ± 1.6 % for the V10 condition
      and 22.4 ± 1.5 % for the C10 condition.
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'sd', variable='duty_factor', step=0, condition='C10')
  figures:
  - exp_grf_mean
- id: t2.duty_factor
  section: 3.2 Simulation results
  quantity: Table 2, Duty factor
  unit: '%'
  value: 26.2
  tolerance: 0.05
  source:
    where: Table 2 (tab:GaitProperties)
    quote: Duty factor [%] 26.2
  data: simulation
  outputs:
  - results/tables/table2_gait_properties.csv
  expr: cell('results/tables/table2_gait_properties.csv', 'value', property='Duty factor')
  explanation: the base gait is solved for the trunk excursion 4.45 deg with c read as 680 N s m⁻² (see m.sim.damping_c);
    its stance comes out 0.17 s and the duty factor 26.3 % (stance time / (2 × apex-to-apex step time))
  figures:
  - sim_trajectories
- id: t2.stance_time
  section: 3.2 Simulation results
  quantity: Table 2, Stance time
  unit: s
  value: 0.16
  tolerance: 0.005
  source:
    where: Table 2 (tab:GaitProperties)
    quote: Stance time [s] 0.16
  data: simulation
  outputs:
  - results/tables/table2_gait_properties.csv
  expr: cell('results/tables/table2_gait_properties.csv', 'value', property='Stance time')
  explanation: the base gait is solved for the trunk excursion 4.45 deg with c read as 680 N s m⁻² (see m.sim.damping_c);
    its stance comes out 6–7 ms longer than the paper's 0.16 s
  figures:
  - sim_trajectories
- id: t2.forward_speed
  section: 3.2 Simulation results
  quantity: Table 2, Forward speed
  unit: m/s
  value: 5.0
  tolerance: 0.5
  source:
    where: Table 2 (tab:GaitProperties)
    quote: Forward speed [m/s] 5
  data: simulation
  outputs:
  - results/tables/table2_gait_properties.csv
  expr: cell('results/tables/table2_gait_properties.csv', 'value', property='Forward speed')
  figures:
  - sim_trajectories
- id: t2.vp_angle
  section: 3.2 Simulation results
  quantity: Table 2, VP angle
  unit: deg
  value: -180.0
  tolerance: 0.5
  source:
    where: Table 2 (tab:GaitProperties)
    quote: VP angle [deg] -180
  data: simulation
  outputs:
  - results/tables/table2_gait_properties.csv
  expr: cell('results/tables/table2_gait_properties.csv', 'value', property='VP angle')
  figures:
  - sim_trajectories
- id: t2.trunk_angular_excursion
  section: 3.2 Simulation results
  quantity: Table 2, Trunk angular excursion
  unit: deg
  value: 4.45
  tolerance: 0.005
  source:
    where: Table 2 (tab:GaitProperties)
    quote: Trunk angular excursion [deg] 4.45
  data: simulation
  outputs:
  - results/tables/table2_gait_properties.csv
  expr: cell('results/tables/table2_gait_properties.csv', 'value', property='Trunk angular excursion')
  figures:
  - sim_trajectories
- id: t2.leg_angle_at_touch_down
  section: 3.2 Simulation results
  quantity: Table 2, Leg angle at touch-down
  unit: deg
  value: 66.0
  tolerance: 0.5
  source:
    where: Table 2 (tab:GaitProperties)
    quote: Leg angle at touch-down [deg] 66
  data: simulation
  outputs:
  - results/tables/table2_gait_properties.csv
  expr: cell('results/tables/table2_gait_properties.csv', 'value', property='Leg angle at touch-down')
  figures:
  - sim_trajectories
- id: r.sim.duty_factor_text
  section: 3.2 Simulation results
  quantity: duty factor of the base gait (text)
  unit: '%'
  value: 26.2
  tolerance: 0.05
  source:
    where: 3.2 Simulation results
    quote: where the duty factor is calculated as 26.2 % with a stance phase duration of 0.16 s
  data: simulation
  outputs:
  - results/sim/base_gait.nc
  expr: float(nc('results/sim/base_gait.nc', 'duty_factor_pct'))
  explanation: see t2.duty_factor
- id: r.sim.recovery_steps_max
  section: 3.2 Simulation results
  quantity: latest recovery step over the four drops (recovered = apex state back at the fixed point)
  unit: steps
  low: 0.0
  high: 15.0
  tolerance: 0.0
  source:
    where: 3.2 Simulation results
    quote: The generated gaits are able to converge to the initial equilibrium state (i.e., the initial energy level)
      within 15 steps after the step-down perturbation at step 0.
  data: simulation
  outputs:
  - results/tables/stepdown_recovery.csv
  expr: max(np.where(cells('results/tables/stepdown_recovery.csv', 'recovered_at_step') < 0, np.inf, cells('results/tables/stepdown_recovery.csv',
    'recovered_at_step')))
  explanation: "recovery within 15 steps depends on the controller: the default (k_vp = 0 with the VP held at −180 deg and k_xdot0 ratios 0: the controller scan's robust choice, issue 11) recovers all four drops (at steps 10, 11, 15 and 15 in the default build) and is the only scanned setting that does (results/tables/recovery_claims.csv); with the appendix's k_xdot0 ratios no scanned reading of Δθ_C and no k_vp recovers all four within 15 steps (the former default, apex_angle_change with k_vp = 0.125 and the appendix's k_xdot0 ratios 0.5 and 0.3, recovers −10 and −20 cm at steps 8 and 16 and falls at −30 and −40 cm); per drop see results/tables/stepdown_recovery.csv; ∞ = a drop that falls or never settles"
- id: r.sim.recovered_within_15.dz10
  section: 3.2 Simulation results
  quantity: recovery step of the -10 cm drop
  unit: steps
  low: 0.0
  high: 15.0
  tolerance: 0.0
  source:
    where: 3.2 Simulation results
    quote: The generated gaits are able to converge to the initial equilibrium state (i.e., the initial energy level)
      within 15 steps after the step-down perturbation at step 0.
  data: simulation
  outputs:
  - results/tables/stepdown_recovery.csv
  expr: float(np.where(cell('results/tables/stepdown_recovery.csv', 'recovered_at_step', dz_m=-0.1) < 0, np.inf,
    cell('results/tables/stepdown_recovery.csv', 'recovered_at_step', dz_m=-0.1)))
  explanation: "recovery within 15 steps depends on the controller: the default (k_vp = 0 with the VP held at −180 deg and k_xdot0 ratios 0: the controller scan's robust choice, issue 11) recovers every drop within 15 steps in the default build; the former default, apex_angle_change with k_vp = 0.125 and the appendix's k_xdot0 ratios 0.5 and 0.3, recovers −10 and −20 cm at steps 8 and 16 and falls at −30 and −40 cm (∞: it falls or never settles; see results/tables/stepdown_recovery.csv and results/tables/recovery_claims.csv)"
  figures:
  - sim_trajectories
  - sim_kvp_scan
- id: r.sim.recovered_within_15.dz20
  section: 3.2 Simulation results
  quantity: recovery step of the -20 cm drop
  unit: steps
  low: 0.0
  high: 15.0
  tolerance: 0.0
  source:
    where: 3.2 Simulation results
    quote: The generated gaits are able to converge to the initial equilibrium state (i.e., the initial energy level)
      within 15 steps after the step-down perturbation at step 0.
  data: simulation
  outputs:
  - results/tables/stepdown_recovery.csv
  expr: float(np.where(cell('results/tables/stepdown_recovery.csv', 'recovered_at_step', dz_m=-0.2) < 0, np.inf,
    cell('results/tables/stepdown_recovery.csv', 'recovered_at_step', dz_m=-0.2)))
  explanation: "recovery within 15 steps depends on the controller: the default (k_vp = 0 with the VP held at −180 deg and k_xdot0 ratios 0: the controller scan's robust choice, issue 11) recovers every drop within 15 steps in the default build; the former default, apex_angle_change with k_vp = 0.125 and the appendix's k_xdot0 ratios 0.5 and 0.3, recovers −10 and −20 cm at steps 8 and 16 and falls at −30 and −40 cm (∞: it falls or never settles; see results/tables/stepdown_recovery.csv and results/tables/recovery_claims.csv)"
  figures:
  - sim_trajectories
  - sim_kvp_scan
- id: r.sim.recovered_within_15.dz30
  section: 3.2 Simulation results
  quantity: recovery step of the -30 cm drop
  unit: steps
  low: 0.0
  high: 15.0
  tolerance: 0.0
  source:
    where: 3.2 Simulation results
    quote: The generated gaits are able to converge to the initial equilibrium state (i.e., the initial energy level)
      within 15 steps after the step-down perturbation at step 0.
  data: simulation
  outputs:
  - results/tables/stepdown_recovery.csv
  expr: float(np.where(cell('results/tables/stepdown_recovery.csv', 'recovered_at_step', dz_m=-0.3) < 0, np.inf,
    cell('results/tables/stepdown_recovery.csv', 'recovered_at_step', dz_m=-0.3)))
  explanation: "recovery within 15 steps depends on the controller: the default (k_vp = 0 with the VP held at −180 deg and k_xdot0 ratios 0: the controller scan's robust choice, issue 11) recovers every drop within 15 steps in the default build; the former default, apex_angle_change with k_vp = 0.125 and the appendix's k_xdot0 ratios 0.5 and 0.3, recovers −10 and −20 cm at steps 8 and 16 and falls at −30 and −40 cm (∞: it falls or never settles; see results/tables/stepdown_recovery.csv and results/tables/recovery_claims.csv)"
  figures:
  - sim_trajectories
  - sim_kvp_scan
- id: r.sim.recovered_within_15.dz40
  section: 3.2 Simulation results
  quantity: recovery step of the -40 cm drop
  unit: steps
  low: 0.0
  high: 15.0
  tolerance: 0.0
  source:
    where: 3.2 Simulation results
    quote: The generated gaits are able to converge to the initial equilibrium state (i.e., the initial energy level)
      within 15 steps after the step-down perturbation at step 0.
  data: simulation
  outputs:
  - results/tables/stepdown_recovery.csv
  expr: float(np.where(cell('results/tables/stepdown_recovery.csv', 'recovered_at_step', dz_m=-0.4) < 0, np.inf,
    cell('results/tables/stepdown_recovery.csv', 'recovered_at_step', dz_m=-0.4)))
  explanation: "recovery within 15 steps depends on the controller: the default (k_vp = 0 with the VP held at −180 deg and k_xdot0 ratios 0: the controller scan's robust choice, issue 11) recovers every drop within 15 steps in the default build; the former default, apex_angle_change with k_vp = 0.125 and the appendix's k_xdot0 ratios 0.5 and 0.3, recovers −10 and −20 cm at steps 8 and 16 and falls at −30 and −40 cm (∞: it falls or never settles; see results/tables/stepdown_recovery.csv and results/tables/recovery_claims.csv)"
  figures:
  - sim_trajectories
  - sim_kvp_scan
- id: r.sim.s0.vp_down.lo
  section: 3.2 Simulation results
  quantity: VP shift down relative to the hip at step 0 (vs. step -1), smallest over the drops
  unit: cm
  value: 0.5
  tolerance: 0.05
  source:
    where: 3.2.1 Energy regulation
    quote: The position of the VP with respect to the hip shifts downward by 0.5-1.9 cm depending on the drop height
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  expr: min(-100.0 * (nc('results/sim/stepdown.nc', 'vp_hip_z_m', step=0) - nc('results/sim/stepdown.nc', 'vp_hip_z_m',
    step=-1)))
  figures:
  - sim_trajectories
- id: r.sim.s0.vp_down.hi
  section: 3.2 Simulation results
  quantity: VP shift down relative to the hip at step 0 (vs. step -1), largest over the drops
  unit: cm
  value: 1.9
  tolerance: 0.05
  source:
    where: 3.2.1 Energy regulation
    quote: The position of the VP with respect to the hip shifts downward by 0.5-1.9 cm depending on the drop height
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  expr: max(-100.0 * (nc('results/sim/stepdown.nc', 'vp_hip_z_m', step=0) - nc('results/sim/stepdown.nc', 'vp_hip_z_m',
    step=-1)))
  figures:
  - sim_trajectories
- id: r.sim.s0.hip_work_net_positive
  section: 3.2 Simulation results
  quantity: net hip work at step 0, smallest over the drops (positive)
  unit: J
  low: 0.0
  tolerance: 0.0
  source:
    where: 3.2.1 Energy regulation
    quote: Consequently, the net hip work remains positive
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  expr: min(nc('results/sim/stepdown.nc', 'hip_work_net_j', step=0))
  figures:
  - sim_energy
- id: r.sim.s0.hip_work_net_fold.lo
  section: 3.2 Simulation results
  quantity: net hip work at step 0, fold change vs. equilibrium, smallest over the drops
  unit: '1'
  value: 0.7
  tolerance: 0.05
  source:
    where: 3.2.1 Energy regulation
    quote: its magnitude increases by 0.7 to 1.7 fold
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  - results/sim/base_gait.nc
  expr: min(fold(nc('results/sim/stepdown.nc', 'hip_work_net_j', step=0), float(nc('results/sim/base_gait.nc', 'hip_work_net_j'))))
  figures:
  - sim_energy
- id: r.sim.s0.hip_work_net_fold.hi
  section: 3.2 Simulation results
  quantity: net hip work at step 0, fold change vs. equilibrium, largest over the drops
  unit: '1'
  value: 1.7
  tolerance: 0.05
  source:
    where: 3.2.1 Energy regulation
    quote: its magnitude increases by 0.7 to 1.7 fold
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  - results/sim/base_gait.nc
  expr: max(fold(nc('results/sim/stepdown.nc', 'hip_work_net_j', step=0), float(nc('results/sim/base_gait.nc', 'hip_work_net_j'))))
  figures:
  - sim_energy
- id: r.sim.s0.leg_deflection_fold.lo
  section: 3.2 Simulation results
  quantity: maximal leg deflection at step 0, fold change vs. equilibrium, smallest over the drops
  unit: '1'
  value: 0.95
  tolerance: 0.005
  source:
    where: 3.2.1 Energy regulation
    quote: The leg deflection increases by 0.95 to 3 fold, whose value is linearly proportional to the leg spring
      energy
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  - results/sim/base_gait.nc
  expr: min(fold(nc('results/sim/stepdown.nc', 'leg_deflection_m', step=0), float(nc('results/sim/base_gait.nc',
    'leg_deflection_m'))))
  explanation: 'the paper''s ''leg deflection'' folds match the folds of the peak spring energy (variable spring_energy_max_j:
    0.94–3.06 in the default build), not of the deflection itself; the paper most likely reports spring energy under
    that name'
  figures:
  - sim_energy
- id: r.sim.s0.leg_deflection_fold.hi
  section: 3.2 Simulation results
  quantity: maximal leg deflection at step 0, fold change vs. equilibrium, largest over the drops
  unit: '1'
  value: 3.0
  tolerance: 0.5
  source:
    where: 3.2.1 Energy regulation
    quote: The leg deflection increases by 0.95 to 3 fold, whose value is linearly proportional to the leg spring
      energy
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  - results/sim/base_gait.nc
  expr: max(fold(nc('results/sim/stepdown.nc', 'leg_deflection_m', step=0), float(nc('results/sim/base_gait.nc',
    'leg_deflection_m'))))
  explanation: 'the paper''s ''leg deflection'' folds match the folds of the peak spring energy (variable spring_energy_max_j:
    0.94–3.06 in the default build), not of the deflection itself; the paper most likely reports spring energy under
    that name'
  figures:
  - sim_energy
- id: r.sim.s0.damper_fold.lo
  section: 3.2 Simulation results
  quantity: damper dissipation at step 0, fold change vs. equilibrium, smallest over the drops
  unit: '1'
  value: 1.5
  tolerance: 0.05
  source:
    where: 3.2.1 Energy regulation
    quote: The leg damper dissipates 1.5 to 6 fold more energy compared to its equilibrium condition
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  - results/sim/base_gait.nc
  expr: min(fold(nc('results/sim/stepdown.nc', 'damper_work_j', step=0), float(nc('results/sim/base_gait.nc', 'damper_work_j'))))
  figures:
  - sim_energy
- id: r.sim.s0.damper_fold.hi
  section: 3.2 Simulation results
  quantity: damper dissipation at step 0, fold change vs. equilibrium, largest over the drops
  unit: '1'
  value: 6.0
  tolerance: 0.5
  source:
    where: 3.2.1 Energy regulation
    quote: The leg damper dissipates 1.5 to 6 fold more energy compared to its equilibrium condition
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  - results/sim/base_gait.nc
  expr: max(fold(nc('results/sim/stepdown.nc', 'damper_work_j', step=0), float(nc('results/sim/base_gait.nc', 'damper_work_j'))))
  figures:
  - sim_energy
- id: r.sim.s1.vp_left.lo
  section: 3.2 Simulation results
  quantity: VP shift left relative to the hip at step 1 (vs. step -1), smallest over the drops
  unit: cm
  value: 1.2
  tolerance: 0.05
  source:
    where: 3.2.1 Energy regulation
    quote: The reactive response of the VP starts at step 1, where the target VP is shifted to left by 1.2-2.8 cm
      and down by 0.6-2.9 cm depending on the drop height
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  expr: min(-100.0 * (nc('results/sim/stepdown.nc', 'vp_hip_x_m', step=1) - nc('results/sim/stepdown.nc', 'vp_hip_x_m',
    step=-1)))
  explanation: "the VP shift of step 1 is set by the VP-angle law, whose trunk measure Δθ_C the paper does not define; the default controller (k_vp = 0 with the VP held at −180 deg and k_xdot0 ratios 0: the controller scan's robust choice, issue 11) was chosen to recover all four drops, not to fit the step-1 numbers (results/tables/recovery_claims.csv): it gives 1.27–3.19 cm in the default build (the former default, apex_angle_change with k_vp = 0.125 and the appendix's k_xdot0 ratios 0.5 and 0.3: 1.30–3.12 cm)"
  figures:
  - sim_trajectories
- id: r.sim.s1.vp_left.hi
  section: 3.2 Simulation results
  quantity: VP shift left relative to the hip at step 1 (vs. step -1), largest over the drops
  unit: cm
  value: 2.8
  tolerance: 0.05
  source:
    where: 3.2.1 Energy regulation
    quote: The reactive response of the VP starts at step 1, where the target VP is shifted to left by 1.2-2.8 cm
      and down by 0.6-2.9 cm depending on the drop height
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  expr: max(-100.0 * (nc('results/sim/stepdown.nc', 'vp_hip_x_m', step=1) - nc('results/sim/stepdown.nc', 'vp_hip_x_m',
    step=-1)))
  explanation: "the VP shift of step 1 is set by the VP-angle law, whose trunk measure Δθ_C the paper does not define; the default controller (k_vp = 0 with the VP held at −180 deg and k_xdot0 ratios 0: the controller scan's robust choice, issue 11) was chosen to recover all four drops, not to fit the step-1 numbers (results/tables/recovery_claims.csv): it gives 1.27–3.19 cm in the default build (the former default, apex_angle_change with k_vp = 0.125 and the appendix's k_xdot0 ratios 0.5 and 0.3: 1.30–3.12 cm)"
  figures:
  - sim_trajectories
- id: r.sim.s1.vp_down.lo
  section: 3.2 Simulation results
  quantity: VP shift down relative to the hip at step 1 (vs. step -1), smallest over the drops
  unit: cm
  value: 0.6
  tolerance: 0.05
  source:
    where: 3.2.1 Energy regulation
    quote: shifted to left by 1.2-2.8 cm and down by 0.6-2.9 cm depending on the drop height
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  expr: min(-100.0 * (nc('results/sim/stepdown.nc', 'vp_hip_z_m', step=1) - nc('results/sim/stepdown.nc', 'vp_hip_z_m',
    step=-1)))
  explanation: the VP shift of step 1 is set by the VP-angle law, whose trunk measure Δθ_C the paper does not define
    (see r.sim.s1.vp_left)
  figures:
  - sim_trajectories
- id: r.sim.s1.vp_down.hi
  section: 3.2 Simulation results
  quantity: VP shift down relative to the hip at step 1 (vs. step -1), largest over the drops
  unit: cm
  value: 2.9
  tolerance: 0.05
  source:
    where: 3.2.1 Energy regulation
    quote: shifted to left by 1.2-2.8 cm and down by 0.6-2.9 cm depending on the drop height
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  expr: max(-100.0 * (nc('results/sim/stepdown.nc', 'vp_hip_z_m', step=1) - nc('results/sim/stepdown.nc', 'vp_hip_z_m',
    step=-1)))
  explanation: the VP shift of step 1 is set by the VP-angle law, whose trunk measure Δθ_C the paper does not define
    (see r.sim.s1.vp_left)
  figures:
  - sim_trajectories
- id: r.sim.s1.hip_work_neg_fold.lo
  section: 3.2 Simulation results
  quantity: negative hip work at step 1, fold change vs. equilibrium, smallest over the drops
  unit: '1'
  value: 1.4
  tolerance: 0.05
  source:
    where: 3.2.1 Energy regulation
    quote: The left shift in VP causes a 1.4 to 3.8 fold increase in the negative hip work
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  - results/sim/base_gait.nc
  expr: min(fold(abs(nc('results/sim/stepdown.nc', 'hip_work_neg_j', step=1)), abs(float(nc('results/sim/base_gait.nc',
    'hip_work_neg_j')))))
  figures:
  - sim_energy
- id: r.sim.s1.hip_work_neg_fold.hi
  section: 3.2 Simulation results
  quantity: negative hip work at step 1, fold change vs. equilibrium, largest over the drops
  unit: '1'
  value: 3.8
  tolerance: 0.05
  source:
    where: 3.2.1 Energy regulation
    quote: The left shift in VP causes a 1.4 to 3.8 fold increase in the negative hip work
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  - results/sim/base_gait.nc
  expr: max(fold(abs(nc('results/sim/stepdown.nc', 'hip_work_neg_j', step=1)), abs(float(nc('results/sim/base_gait.nc',
    'hip_work_neg_j')))))
  figures:
  - sim_energy
- id: r.sim.s1.hip_work_net_negative
  section: 3.2 Simulation results
  quantity: net hip work at step 1, largest over the drops (negative)
  unit: J
  high: 0.0
  tolerance: 0.0
  source:
    where: 3.2.1 Energy regulation
    quote: and the net hip work becomes negative
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  expr: max(nc('results/sim/stepdown.nc', 'hip_work_net_j', step=1))
  figures:
  - sim_energy
- id: r.sim.s1.leg_deflection_fold.lo
  section: 3.2 Simulation results
  quantity: maximal leg deflection at step 1, fold change vs. equilibrium, smallest over the drops
  unit: '1'
  value: 0.7
  tolerance: 0.05
  source:
    where: 3.2.1 Energy regulation
    quote: The leg deflects 0.7 to 2.3 fold larger than its equilibrium value
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  - results/sim/base_gait.nc
  expr: min(fold(nc('results/sim/stepdown.nc', 'leg_deflection_m', step=1), float(nc('results/sim/base_gait.nc',
    'leg_deflection_m'))))
  explanation: "as at step 0, the paper's 'leg deflection' folds are most likely folds of the peak spring energy (spring_energy_max_j: 0.58–2.17 in the default build, whose step 1 follows the default controller, k_vp = 0 with the VP held at −180 deg and k_xdot0 ratios 0: the controller scan's robust choice, issue 11; 0.70–2.32 with the former default, apex_angle_change with k_vp = 0.125 and the appendix's k_xdot0 ratios 0.5 and 0.3)"
  figures:
  - sim_energy
- id: r.sim.s1.leg_deflection_fold.hi
  section: 3.2 Simulation results
  quantity: maximal leg deflection at step 1, fold change vs. equilibrium, largest over the drops
  unit: '1'
  value: 2.3
  tolerance: 0.05
  source:
    where: 3.2.1 Energy regulation
    quote: The leg deflects 0.7 to 2.3 fold larger than its equilibrium value
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  - results/sim/base_gait.nc
  expr: max(fold(nc('results/sim/stepdown.nc', 'leg_deflection_m', step=1), float(nc('results/sim/base_gait.nc',
    'leg_deflection_m'))))
  explanation: "as at step 0, the paper's 'leg deflection' folds are most likely folds of the peak spring energy (spring_energy_max_j: 0.58–2.17 in the default build, whose step 1 follows the default controller, k_vp = 0 with the VP held at −180 deg and k_xdot0 ratios 0: the controller scan's robust choice, issue 11; 0.70–2.32 with the former default, apex_angle_change with k_vp = 0.125 and the appendix's k_xdot0 ratios 0.5 and 0.3)"
  figures:
  - sim_energy
- id: r.sim.s1.damper_fold.lo
  section: 3.2 Simulation results
  quantity: damper dissipation at step 1, fold change vs. equilibrium, smallest over the drops
  unit: '1'
  value: 1.0
  tolerance: 0.5
  source:
    where: 3.2.1 Energy regulation
    quote: and the leg damper removes between 1 and 4.1 fold more energy
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  - results/sim/base_gait.nc
  expr: min(fold(nc('results/sim/stepdown.nc', 'damper_work_j', step=1), float(nc('results/sim/base_gait.nc', 'damper_work_j'))))
  figures:
  - sim_energy
- id: r.sim.s1.damper_fold.hi
  section: 3.2 Simulation results
  quantity: damper dissipation at step 1, fold change vs. equilibrium, largest over the drops
  unit: '1'
  value: 4.1
  tolerance: 0.05
  source:
    where: 3.2.1 Energy regulation
    quote: and the leg damper removes between 1 and 4.1 fold more energy
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  - results/sim/base_gait.nc
  expr: max(fold(nc('results/sim/stepdown.nc', 'damper_work_j', step=1), float(nc('results/sim/base_gait.nc', 'damper_work_j'))))
  figures:
  - sim_energy
- id: r.sim.s1.trunk_lean.lo
  section: 3.2 Simulation results
  quantity: trunk angular excursion at step 1, smallest over the drops
  unit: deg
  value: 5.0
  tolerance: 0.5
  source:
    where: Figure 7 caption
    quote: The GRF vectors of step 1 causes a forward trunk lean of 5 to 10 deg
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  expr: min(nc('results/sim/stepdown.nc', 'trunk_excursion_deg', step=1))
  explanation: the trunk motion after step 0 depends on the VP-angle law, whose trunk measure Δθ_C the paper does
    not define
  figures:
  - sim_trajectories
- id: r.sim.s1.trunk_lean.hi
  section: 3.2 Simulation results
  quantity: trunk angular excursion at step 1, largest over the drops
  unit: deg
  value: 10.0
  tolerance: 0.5
  source:
    where: Figure 7 caption
    quote: The GRF vectors of step 1 causes a forward trunk lean of 5 to 10 deg
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  expr: max(nc('results/sim/stepdown.nc', 'trunk_excursion_deg', step=1))
  explanation: the trunk motion after step 0 depends on the VP-angle law, whose trunk measure Δθ_C the paper does
    not define
  figures:
  - sim_trajectories
- id: r.sim.base.peak_grf_z
  section: 3.2 Simulation results
  quantity: peak vertical GRF of the equilibrium
  unit: BW
  value: 3.0
  tolerance: 0.5
  source:
    where: 3.2.2 GRF analysis
    quote: The peak vertical GRF magnitude of the equilibrium state is 3 BW.
  data: simulation
  outputs:
  - results/sim/base_gait.nc
  expr: float(nc('results/sim/base_gait.nc', 'peak_grf_z_bw'))
  figures:
  - sim_grf_impulses
- id: r.sim.s0.peak_grf_z.lo
  section: 3.2 Simulation results
  quantity: peak vertical GRF at step 0, smallest over the drops
  unit: BW
  value: 4.2
  tolerance: 0.05
  source:
    where: 3.2.2 GRF analysis
    quote: It increases to 4.2-6.1 BW at step 0 with the step-down
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  expr: min(nc('results/sim/stepdown.nc', 'peak_grf_z_bw', step=0))
  figures:
  - sim_grf_impulses
- id: r.sim.s0.peak_grf_z.hi
  section: 3.2 Simulation results
  quantity: peak vertical GRF at step 0, largest over the drops
  unit: BW
  value: 6.1
  tolerance: 0.05
  source:
    where: 3.2.2 GRF analysis
    quote: It increases to 4.2-6.1 BW at step 0 with the step-down
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  expr: max(nc('results/sim/stepdown.nc', 'peak_grf_z_bw', step=0))
  figures:
  - sim_grf_impulses
- id: r.sim.base.impulse_z
  section: 3.2 Simulation results
  quantity: net vertical impulse of the equilibrium
  unit: '1'
  value: 1.0
  tolerance: 0.5
  source:
    where: 3.2.2 GRF analysis
    quote: the normalized vertical impulse increases from 1 to 1.4-2.2 at step 0
  data: simulation
  outputs:
  - results/sim/base_gait.nc
  expr: float(nc('results/sim/base_gait.nc', 'impulse_z_norm'))
  figures:
  - sim_grf_impulses
- id: r.sim.s0.impulse_z.lo
  section: 3.2 Simulation results
  quantity: net vertical impulse at step 0, smallest over the drops
  unit: '1'
  value: 1.4
  tolerance: 0.05
  source:
    where: 3.2.2 GRF analysis
    quote: the normalized vertical impulse increases from 1 to 1.4-2.2 at step 0
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  expr: min(nc('results/sim/stepdown.nc', 'impulse_z_norm', step=0))
  explanation: the paper's discussion gives 1.46 for step 0 of the -10 cm drop (claim d.impulse_z.model.step0, reproduced);
    the range's 1.4 is that value truncated
  figures:
  - sim_grf_impulses
- id: r.sim.s0.impulse_z.hi
  section: 3.2 Simulation results
  quantity: net vertical impulse at step 0, largest over the drops
  unit: '1'
  value: 2.2
  tolerance: 0.05
  source:
    where: 3.2.2 GRF analysis
    quote: the normalized vertical impulse increases from 1 to 1.4-2.2 at step 0
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  expr: max(nc('results/sim/stepdown.nc', 'impulse_z_norm', step=0))
  explanation: the paper's discussion gives 1.46 for step 0 of the -10 cm drop (claim d.impulse_z.model.step0, reproduced);
    the range's 1.4 is that value truncated
  figures:
  - sim_grf_impulses
- id: r.sim.base.peak_grf_x
  section: 3.2 Simulation results
  quantity: peak horizontal GRF of the equilibrium
  unit: BW
  value: 0.6
  tolerance: 0.05
  source:
    where: 3.2.2 GRF analysis
    quote: The peak horizontal GRF magnitude of the equilibrium state amounts to 0.6 BW.
  data: simulation
  outputs:
  - results/sim/base_gait.nc
  expr: float(nc('results/sim/base_gait.nc', 'peak_grf_x_bw'))
  figures:
  - sim_grf_impulses
- id: r.sim.s0.peak_grf_x.lo
  section: 3.2 Simulation results
  quantity: peak horizontal GRF at step 0, smallest over the drops
  unit: BW
  value: 0.9
  tolerance: 0.05
  source:
    where: 3.2.2 GRF analysis
    quote: It increases to 0.9-1.4 BW at step 0
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  expr: min(nc('results/sim/stepdown.nc', 'peak_grf_x_bw', step=0))
  figures:
  - sim_grf_impulses
- id: r.sim.s0.peak_grf_x.hi
  section: 3.2 Simulation results
  quantity: peak horizontal GRF at step 0, largest over the drops
  unit: BW
  value: 1.4
  tolerance: 0.05
  source:
    where: 3.2.2 GRF analysis
    quote: It increases to 0.9-1.4 BW at step 0
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  expr: max(nc('results/sim/stepdown.nc', 'peak_grf_x_bw', step=0))
  figures:
  - sim_grf_impulses
- id: r.sim.base.impulse_net_x
  section: 3.2 Simulation results
  quantity: net horizontal impulse of the equilibrium
  unit: '1'
  value: 0.0
  tolerance: 0.005
  source:
    where: 3.2.2 GRF analysis
    quote: The net horizontal GRF impulse is zero at the equilibrium state
  data: simulation
  outputs:
  - results/sim/base_gait.nc
  expr: float(nc('results/sim/base_gait.nc', 'impulse_net_x_norm'))
  figures:
  - sim_grf_impulses
- id: r.sim.s0.impulse_net_x_positive
  section: 3.2 Simulation results
  quantity: net horizontal impulse at step 0, smallest over the drops (positive)
  unit: '1'
  low: 0.0
  tolerance: 0.0
  source:
    where: 3.2.2 GRF analysis
    quote: It becomes positive at the step-down perturbation, leading to a net horizontal acceleration of the CoM.
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  expr: min(nc('results/sim/stepdown.nc', 'impulse_net_x_norm', step=0))
  figures:
  - sim_grf_impulses
- id: r.sim.s1.impulse_net_x_negative
  section: 3.2 Simulation results
  quantity: net horizontal impulse at step 1, largest over the drops (negative)
  unit: '1'
  high: 0.0
  tolerance: 0.0
  source:
    where: 3.2.2 GRF analysis
    quote: In step 1, the VPbl is adjusted with respect to the change in the state and causes the impulse to decelerate
      the body
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  expr: max(nc('results/sim/stepdown.nc', 'impulse_net_x_norm', step=1))
  figures:
  - sim_grf_impulses
- id: a4.peak_grf_z_ratio.dz10
  section: A.4 Simulated GRFs and impulses
  quantity: peak vertical GRF at step 0 over the equilibrium peak, -10 cm
  unit: '1'
  value: 1.4
  tolerance: 0.05
  source:
    where: Figure A4 caption
    quote: Between steps 4-5, the peak vertical GRF increases 1.4 fold for -10 cm drop and 2 fold for -40 cm drop.
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  - results/sim/base_gait.nc
  expr: float(nc('results/sim/stepdown.nc', 'peak_grf_z_bw', dz=-0.1, step=0)) / float(nc('results/sim/base_gait.nc',
    'peak_grf_z_bw'))
  explanation: read as the ratio of the step-0 peak to the equilibrium peak (the caption's 'between steps 4-5' is
    not explained)
  figures:
  - sim_grf_impulses
- id: a4.peak_grf_z_ratio.dz40
  section: A.4 Simulated GRFs and impulses
  quantity: peak vertical GRF at step 0 over the equilibrium peak, -40 cm
  unit: '1'
  value: 2.0
  tolerance: 0.5
  source:
    where: Figure A4 caption
    quote: Between steps 4-5, the peak vertical GRF increases 1.4 fold for -10 cm drop and 2 fold for -40 cm drop.
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  - results/sim/base_gait.nc
  expr: float(nc('results/sim/stepdown.nc', 'peak_grf_z_bw', dz=-0.4, step=0)) / float(nc('results/sim/base_gait.nc',
    'peak_grf_z_bw'))
  explanation: read as the ratio of the step-0 peak to the equilibrium peak (the caption's 'between steps 4-5' is
    not explained)
  figures:
  - sim_grf_impulses
- id: a4.impulse_z_ratio.step0
  section: A.4 Simulated GRFs and impulses
  quantity: net vertical impulse at step 0, −40 cm over −10 cm
  unit: '1'
  value: 1.53
  tolerance: 0.005
  source:
    where: Figure A4 caption
    quote: As the step-down height increases from -10 to -40 cm the vertical impulse increases 1.53 fold from its
      initial value for step 0 and 1.48 fold for step 1
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  expr: float(nc('results/sim/stepdown.nc', 'impulse_z_norm', dz=-0.4, step=0)) / float(nc('results/sim/stepdown.nc',
    'impulse_z_norm', dz=-0.1, step=0))
  explanation: read as the ratio of the −40 cm to the −10 cm impulse at the same step; the caption does not define
    'fold' here
  figures:
  - sim_grf_impulses
- id: a4.impulse_z_ratio.step1
  section: A.4 Simulated GRFs and impulses
  quantity: net vertical impulse at step 1, −40 cm over −10 cm
  unit: '1'
  value: 1.48
  tolerance: 0.005
  source:
    where: Figure A4 caption
    quote: As the step-down height increases from -10 to -40 cm the vertical impulse increases 1.53 fold from its
      initial value for step 0 and 1.48 fold for step 1
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  expr: float(nc('results/sim/stepdown.nc', 'impulse_z_norm', dz=-0.4, step=1)) / float(nc('results/sim/stepdown.nc',
    'impulse_z_norm', dz=-0.1, step=1))
  explanation: read as the ratio of the −40 cm to the −10 cm impulse at the same step; the caption does not define
    'fold' here
  figures:
  - sim_grf_impulses
- id: d.r2.V0
  section: 4.1 VP quality and location in human gait
  quantity: R² of step 0, 90 % dataset, V0
  unit: '%'
  value: 92.0
  tolerance: 0.5
  source:
    where: 4.1 VP quality and location
    quote: the R² values for level running are high, where R² ≈ 92 %
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='r2_90', step=0, condition='V0')
  figures:
  - exp_vp_by_condition
- id: d.r2.V10
  section: 4.1 VP quality and location in human gait
  quantity: R² of step 0, 90 % dataset, V10
  unit: '%'
  value: 83.0
  tolerance: 0.5
  source:
    where: 4.1 VP quality and location
    quote: the R² values get significantly lower for the visible drop condition, where R² ≈ 83 %
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='r2_90', step=0, condition='V10')
  figures:
  - exp_vp_by_condition
- id: d.r2.C10
  section: 4.1 VP quality and location in human gait
  quantity: R² of step 0, 90 % dataset, C10
  unit: '%'
  value: 69.0
  tolerance: 0.5
  source:
    where: 4.1 VP quality and location
    quote: the R² of the camouflaged drop conditions are even lower than for the visible drop conditions, where
      R² ≈ 69 %
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'mean', variable='r2_90', step=0, condition='C10')
  figures:
  - exp_vp_by_condition
- id: d.vpz.mean
  section: 4.1 VP quality and location in human gait
  quantity: mean VPz of step 0, 90 % dataset, over V0, V10, C10
  unit: cm
  value: -32.2
  tolerance: 0.05
  source:
    where: 4.1 VP quality and location
    quote: as the mean value of the estimated points is -32.2 cm and is significantly below the CoM
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: mean([cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_90', step=0, condition='V0'),
    cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_90', step=0, condition='V10'), cell('results/tables/table1_vp_statistics.csv',
    'mean', variable='vp_z_90', step=0, condition='C10')])
  figures:
  - exp_vp_by_condition
- id: d.vpz.below.p
  section: 4.1 VP quality and location in human gait
  quantity: largest Šidák-corrected p, VPz < 0, step 0, 90 %
  unit: '1'
  high: 0.05
  tolerance: 0.0
  source:
    where: 4.1 VP quality and location
    quote: and is significantly below the CoM
  data: experiment
  outputs:
  - results/exp/stats_vp_ttest_vs_zero.csv
  expr: max(cells('results/exp/stats_vp_ttest_vs_zero.csv', 'p_sidak', coordinate='z', step=0, dataset=90))
- id: d.cope_up_to
  section: 4.1 VP quality and location in human gait
  quantity: largest recovered drop over the leg length
  unit: '1'
  value: 0.4
  tolerance: 0.05
  source:
    where: 4 Discussion (opening)
    quote: show that the VPb as a controller can cope with step-down perturbations up to 0.4 times the leg length
  data: simulation
  outputs:
  - results/tables/stepdown_recovery.csv
  - results/sim/base_gait.nc
  expr: max(-cells('results/tables/stepdown_recovery.csv', 'dz_m', status='ok')) / float(ncjson('results/sim/base_gait.nc',
    'model_parameters', 'leg_length_m'))
  explanation: "drops up to 0.4 leg lengths recover with the default controller (k_vp = 0 with the VP held at −180 deg and k_xdot0 ratios 0: the controller scan's robust choice, issue 11); with the former default, apex_angle_change with k_vp = 0.125 and the appendix's k_xdot0 ratios 0.5 and 0.3, the −30 and −40 cm drops fall (see r.sim.recovered_within_15.* and results/tables/stepdown_recovery.csv)"
- id: d.level.com_height_max.exp
  section: 4.2 Experiments vs. model
  quantity: CoM height, maximum in stance, level running (V0)
  unit: m
  value: 1.05
  tolerance: 0.005
  source:
    where: 4.2 Experiments vs. model
    quote: Concerning the CoM dynamics, the predicted CoM height correlates closely with the actual CoM height in
      level running, both of which fluctuate between 1.05-1.00 m with 5 cm vertical displacement
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='com_height_max_m', experiment_condition='V0',
    model_step=-1)
  figures:
  - compare_com_states_se
- id: d.level.com_height_min.exp
  section: 4.2 Experiments vs. model
  quantity: CoM height, minimum in stance, level running (V0)
  unit: m
  value: 1.0
  tolerance: 0.005
  source:
    where: 4.2 Experiments vs. model
    quote: Concerning the CoM dynamics, the predicted CoM height correlates closely with the actual CoM height in
      level running, both of which fluctuate between 1.05-1.00 m with 5 cm vertical displacement
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='com_height_min_m', experiment_condition='V0',
    model_step=-1)
  figures:
  - compare_com_states_se
- id: d.level.com_displacement.exp
  section: 4.2 Experiments vs. model
  quantity: CoM vertical displacement in stance, level running (V0)
  unit: cm
  value: 5.0
  tolerance: 0.5
  source:
    where: 4.2 Experiments vs. model
    quote: Concerning the CoM dynamics, the predicted CoM height correlates closely with the actual CoM height in
      level running, both of which fluctuate between 1.05-1.00 m with 5 cm vertical displacement
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: 100.0 * (cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='com_height_max_m', experiment_condition='V0',
    model_step=-1) - cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='com_height_min_m', experiment_condition='V0',
    model_step=-1))
  figures:
  - compare_com_states_se
- id: d.level.com_height_max.model
  section: 4.2 Experiments vs. model
  quantity: CoM height, maximum in stance, level running (model step -1)
  unit: m
  value: 1.05
  tolerance: 0.005
  source:
    where: 4.2 Experiments vs. model
    quote: Concerning the CoM dynamics, the predicted CoM height correlates closely with the actual CoM height in
      level running, both of which fluctuate between 1.05-1.00 m with 5 cm vertical displacement
  data: simulation
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'model_value', quantity='com_height_max_m', experiment_condition='V0',
    model_step=-1)
  figures:
  - compare_com_states_se
- id: d.level.com_height_min.model
  section: 4.2 Experiments vs. model
  quantity: CoM height, minimum in stance, level running (model step -1)
  unit: m
  value: 1.0
  tolerance: 0.005
  source:
    where: 4.2 Experiments vs. model
    quote: Concerning the CoM dynamics, the predicted CoM height correlates closely with the actual CoM height in
      level running, both of which fluctuate between 1.05-1.00 m with 5 cm vertical displacement
  data: simulation
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'model_value', quantity='com_height_min_m', experiment_condition='V0',
    model_step=-1)
  figures:
  - compare_com_states_se
- id: d.level.com_displacement.model
  section: 4.2 Experiments vs. model
  quantity: CoM vertical displacement in stance, level running (model step -1)
  unit: cm
  value: 5.0
  tolerance: 0.5
  source:
    where: 4.2 Experiments vs. model
    quote: Concerning the CoM dynamics, the predicted CoM height correlates closely with the actual CoM height in
      level running, both of which fluctuate between 1.05-1.00 m with 5 cm vertical displacement
  data: simulation
  outputs:
  - results/tables/exp_vs_model.csv
  expr: 100.0 * (cell('results/tables/exp_vs_model.csv', 'model_value', quantity='com_height_max_m', experiment_condition='V0',
    model_step=-1) - cell('results/tables/exp_vs_model.csv', 'model_value', quantity='com_height_min_m', experiment_condition='V0',
    model_step=-1))
  figures:
  - compare_com_states_se
- id: d.perturbed.com_height_max.V10
  section: 4.2 Experiments vs. model
  quantity: CoM height, maximum in stance, step 0, V10
  unit: m
  value: 1.0
  tolerance: 0.05
  source:
    where: 4.2 Experiments vs. model
    quote: the CoM height alternates between 1.0-0.9 m in the experiments and 1.05-0.85 m in the simulations
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='com_height_max_m', experiment_condition='V10',
    model_step=0)
  figures:
  - compare_com_states_se
- id: d.perturbed.com_height_min.V10
  section: 4.2 Experiments vs. model
  quantity: CoM height, minimum in stance, step 0, V10
  unit: m
  value: 0.9
  tolerance: 0.05
  source:
    where: 4.2 Experiments vs. model
    quote: the CoM height alternates between 1.0-0.9 m in the experiments and 1.05-0.85 m in the simulations
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='com_height_min_m', experiment_condition='V10',
    model_step=0)
  figures:
  - compare_com_states_se
- id: d.perturbed.com_height_max.C10
  section: 4.2 Experiments vs. model
  quantity: CoM height, maximum in stance, step 0, C10
  unit: m
  value: 1.0
  tolerance: 0.05
  source:
    where: 4.2 Experiments vs. model
    quote: the CoM height alternates between 1.0-0.9 m in the experiments and 1.05-0.85 m in the simulations
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='com_height_max_m', experiment_condition='C10',
    model_step=0)
  figures:
  - compare_com_states_se
- id: d.perturbed.com_height_min.C10
  section: 4.2 Experiments vs. model
  quantity: CoM height, minimum in stance, step 0, C10
  unit: m
  value: 0.9
  tolerance: 0.05
  source:
    where: 4.2 Experiments vs. model
    quote: the CoM height alternates between 1.0-0.9 m in the experiments and 1.05-0.85 m in the simulations
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='com_height_min_m', experiment_condition='C10',
    model_step=0)
  figures:
  - compare_com_states_se
- id: d.perturbed.com_height_max.model
  section: 4.2 Experiments vs. model
  quantity: CoM height, maximum in stance, model steps 0 and 1
  unit: m
  value: 1.05
  tolerance: 0.005
  source:
    where: 4.2 Experiments vs. model
    quote: the CoM height alternates between 1.0-0.9 m in the experiments and 1.05-0.85 m in the simulations
  data: simulation
  outputs:
  - results/tables/exp_vs_model.csv
  expr: max([cell('results/tables/exp_vs_model.csv', 'model_value', quantity='com_height_max_m', experiment_condition='V10',
    model_step=0), cell('results/tables/exp_vs_model.csv', 'model_value', quantity='com_height_max_m', experiment_condition='V10',
    model_step=1)])
  explanation: vprun measures the model's CoM height from the ground of each step; the paper's simulated curve most
    likely measures it from the level before the drop, which puts step 0 and 1 up to 10 cm lower
  figures:
  - compare_com_states_se
- id: d.perturbed.com_height_min.model
  section: 4.2 Experiments vs. model
  quantity: CoM height, minimum in stance, model steps 0 and 1
  unit: m
  value: 0.85
  tolerance: 0.005
  source:
    where: 4.2 Experiments vs. model
    quote: the CoM height alternates between 1.0-0.9 m in the experiments and 1.05-0.85 m in the simulations
  data: simulation
  outputs:
  - results/tables/exp_vs_model.csv
  expr: min([cell('results/tables/exp_vs_model.csv', 'model_value', quantity='com_height_min_m', experiment_condition='V10',
    model_step=0), cell('results/tables/exp_vs_model.csv', 'model_value', quantity='com_height_min_m', experiment_condition='V10',
    model_step=1)])
  explanation: vprun measures the model's CoM height from the ground of each step; the paper's simulated curve most
    likely measures it from the level before the drop, which puts step 0 and 1 up to 10 cm lower
  figures:
  - compare_com_states_se
- id: d.speed_td.exp
  section: 4.2 Experiments vs. model
  quantity: forward velocity at touch-down, V0
  unit: m/s
  value: 5.2
  tolerance: 0.05
  source:
    where: 4.2 Experiments vs. model
    quote: The mean forward velocity at leg touch-down is 5.2 m/s in the experiments
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='speed_td_m_per_s', experiment_condition='V0',
    model_step=-1)
  figures:
  - compare_com_states_se
- id: d.speed_td.model
  section: 4.2 Experiments vs. model
  quantity: forward velocity at touch-down, model step -1
  unit: m/s
  value: 5.0
  tolerance: 0.5
  source:
    where: 4.2 Experiments vs. model
    quote: We set the desired speed to 5 m/s
  data: simulation
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'model_value', quantity='speed_td_m_per_s', experiment_condition='V0',
    model_step=-1)
  figures:
  - compare_com_states_se
- id: d.level.speed_drop.exp
  section: 4.2 Experiments vs. model
  quantity: forward-velocity decrease in stance, V0
  unit: m/s
  value: 0.2
  tolerance: 0.05
  source:
    where: 4.2 Experiments vs. model
    quote: For level running, both the experiments and simulations show a 0.2 m/s decrease in forward velocity between
      the leg touch-down and mid-stance phases
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='speed_drop_m_per_s', experiment_condition='V0',
    model_step=-1)
  explanation: vprun reads the decrease as touch-down minus the minimum in stance; the paper reads it off its figure
    between touch-down and mid-stance
  figures:
  - compare_com_states_se
- id: d.level.speed_drop.model
  section: 4.2 Experiments vs. model
  quantity: forward-velocity decrease in stance, model step -1
  unit: m/s
  value: 0.2
  tolerance: 0.05
  source:
    where: 4.2 Experiments vs. model
    quote: For level running, both the experiments and simulations show a 0.2 m/s decrease in forward velocity between
      the leg touch-down and mid-stance phases
  data: simulation
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'model_value', quantity='speed_drop_m_per_s', experiment_condition='V0',
    model_step=-1)
  explanation: vprun reads the decrease as touch-down minus the minimum in stance; the paper reads it off its figure
    between touch-down and mid-stance
  figures:
  - compare_com_states_se
- id: d.speed_drop_pct.V10
  section: 4.2 Experiments vs. model
  quantity: forward-speed drop in stance, V10
  unit: '%'
  value: 4.5
  tolerance: 0.05
  source:
    where: 4.2 Experiments vs. model
    quote: human experimental running shows a drop in forward speed of 4.5 % for V10, and 0.1 % for the C10 condition
      [...] The simulation shows a drop in forward speed of 9.5 % for step 0, and 11.1 % in step 1
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='speed_drop_pct', experiment_condition='V10',
    model_step=0)
  figures:
  - compare_com_states_se
- id: d.speed_drop_pct.C10
  section: 4.2 Experiments vs. model
  quantity: forward-speed drop in stance, C10
  unit: '%'
  value: 0.1
  tolerance: 0.05
  source:
    where: 4.2 Experiments vs. model
    quote: human experimental running shows a drop in forward speed of 4.5 % for V10, and 0.1 % for the C10 condition
      [...] The simulation shows a drop in forward speed of 9.5 % for step 0, and 11.1 % in step 1
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='speed_drop_pct', experiment_condition='C10',
    model_step=0)
  figures:
  - compare_com_states_se
- id: d.speed_drop_pct.model.step0
  section: 4.2 Experiments vs. model
  quantity: forward-speed drop in stance, model step 0
  unit: '%'
  value: 9.5
  tolerance: 0.05
  source:
    where: 4.2 Experiments vs. model
    quote: human experimental running shows a drop in forward speed of 4.5 % for V10, and 0.1 % for the C10 condition
      [...] The simulation shows a drop in forward speed of 9.5 % for step 0, and 11.1 % in step 1
  data: simulation
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'model_value', quantity='speed_drop_pct', experiment_condition='V10',
    model_step=0)
  figures:
  - compare_com_states_se
- id: d.speed_drop_pct.model.step1
  section: 4.2 Experiments vs. model
  quantity: forward-speed drop in stance, model step 1
  unit: '%'
  value: 11.1
  tolerance: 0.05
  source:
    where: 4.2 Experiments vs. model
    quote: human experimental running shows a drop in forward speed of 4.5 % for V10, and 0.1 % for the C10 condition
      [...] The simulation shows a drop in forward speed of 9.5 % for step 0, and 11.1 % in step 1
  data: simulation
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'model_value', quantity='speed_drop_pct', experiment_condition='V10',
    model_step=1)
  explanation: step 1 follows the VP-angle law, whose trunk measure Δθ_C the paper does not define
  figures:
  - compare_com_states_se
- id: d.trunk_excursion.V0
  section: 4.2 Experiments vs. model
  quantity: trunk angular excursion in stance, step 0, V0
  unit: deg
  value: 1.8
  tolerance: 0.05
  source:
    where: 4.2 Experiments vs. model
    quote: The mean trunk angular excursion at step 0 of the experiments is 1.8 deg for V0, 5.5 deg for V10, and
      1.9 deg for the C10 condition
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='trunk_excursion_deg', experiment_condition='V0',
    model_step=-1)
  figures:
  - compare_com_states_se
- id: d.trunk_excursion.V10
  section: 4.2 Experiments vs. model
  quantity: trunk angular excursion in stance, step 0, V10
  unit: deg
  value: 5.5
  tolerance: 0.05
  source:
    where: 4.2 Experiments vs. model
    quote: The mean trunk angular excursion at step 0 of the experiments is 1.8 deg for V0, 5.5 deg for V10, and
      1.9 deg for the C10 condition
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='trunk_excursion_deg', experiment_condition='V10',
    model_step=0)
  figures:
  - compare_com_states_se
- id: d.trunk_excursion.C10
  section: 4.2 Experiments vs. model
  quantity: trunk angular excursion in stance, step 0, C10
  unit: deg
  value: 1.9
  tolerance: 0.05
  source:
    where: 4.2 Experiments vs. model
    quote: The mean trunk angular excursion at step 0 of the experiments is 1.8 deg for V0, 5.5 deg for V10, and
      1.9 deg for the C10 condition
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='trunk_excursion_deg', experiment_condition='C10',
    model_step=0)
  figures:
  - compare_com_states_se
- id: d.trunk_excursion.model.step-1
  section: 4.2 Experiments vs. model
  quantity: trunk angular excursion, model step -1
  unit: deg
  value: 4.5
  tolerance: 0.05
  source:
    where: 4.2 Experiments vs. model
    quote: In the simulations, the trunk angular excursion is set to 4.5 deg for level running [...] The magnitude
      of the trunk rotation at the perturbation step is higher in simulations, and amounts to 7.8 deg at step 0
      and 8.6 deg at step 1
  data: simulation
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'model_value', quantity='trunk_excursion_deg', experiment_condition='V0',
    model_step=-1)
  explanation: the base gait is solved for the 4.45 deg of the paper's Table 2 (claim t2.trunk_angular_excursion,
    reproduced), which the text rounds to 4.5; read off the 101-sample stance curve it is 4.4497
  figures:
  - compare_com_states_se
- id: d.trunk_excursion.model.step0
  section: 4.2 Experiments vs. model
  quantity: trunk angular excursion, model step 0
  unit: deg
  value: 7.8
  tolerance: 0.05
  source:
    where: 4.2 Experiments vs. model
    quote: In the simulations, the trunk angular excursion is set to 4.5 deg for level running [...] The magnitude
      of the trunk rotation at the perturbation step is higher in simulations, and amounts to 7.8 deg at step 0
      and 8.6 deg at step 1
  data: simulation
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'model_value', quantity='trunk_excursion_deg', experiment_condition='V10',
    model_step=0)
  figures:
  - compare_com_states_se
- id: d.trunk_excursion.model.step1
  section: 4.2 Experiments vs. model
  quantity: trunk angular excursion, model step 1
  unit: deg
  value: 8.6
  tolerance: 0.05
  source:
    where: 4.2 Experiments vs. model
    quote: In the simulations, the trunk angular excursion is set to 4.5 deg for level running [...] The magnitude
      of the trunk rotation at the perturbation step is higher in simulations, and amounts to 7.8 deg at step 0
      and 8.6 deg at step 1
  data: simulation
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'model_value', quantity='trunk_excursion_deg', experiment_condition='V10',
    model_step=1)
  explanation: "step 1 follows the VP-angle law, whose trunk measure Δθ_C the paper does not define; the default controller (k_vp = 0 with the VP held at −180 deg and k_xdot0 ratios 0: the controller scan's robust choice, issue 11) gives a smaller step-1 excursion (6.6 deg in the default build; the former default, apex_angle_change with k_vp = 0.125 and the appendix's k_xdot0 ratios 0.5 and 0.3: 9.8 deg)"
  figures:
  - compare_com_states_se
- id: d.level.peak_grf_x.exp
  section: 4.2 Experiments vs. model
  quantity: peak horizontal GRF, V0
  unit: BW
  value: 0.5
  tolerance: 0.05
  source:
    where: 4.2 Experiments vs. model
    quote: The peak horizontal and vertical GRFs amount to 0.5 BW and 3 BW respectively, in both experiments and
      simulations
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='peak_grf_x_bw', experiment_condition='V0',
    model_step=-1)
  figures:
  - compare_grf
- id: d.level.peak_grf_z.exp
  section: 4.2 Experiments vs. model
  quantity: peak vertical GRF, V0
  unit: BW
  value: 3.0
  tolerance: 0.5
  source:
    where: 4.2 Experiments vs. model
    quote: The peak horizontal and vertical GRFs amount to 0.5 BW and 3 BW respectively, in both experiments and
      simulations
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='peak_grf_z_bw', experiment_condition='V0',
    model_step=-1)
  figures:
  - compare_grf
- id: d.level.peak_grf_x.model
  section: 4.2 Experiments vs. model
  quantity: peak horizontal GRF, model step -1
  unit: BW
  value: 0.5
  tolerance: 0.05
  source:
    where: 4.2 Experiments vs. model
    quote: The peak horizontal and vertical GRFs amount to 0.5 BW and 3 BW respectively, in both experiments and
      simulations
  data: simulation
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'model_value', quantity='peak_grf_x_bw', experiment_condition='V0',
    model_step=-1)
  explanation: the paper's own section 3.2.2 gives 0.6 BW for the same equilibrium (claim r.sim.base.peak_grf_x)
  figures:
  - compare_grf
- id: d.level.peak_grf_z.model
  section: 4.2 Experiments vs. model
  quantity: peak vertical GRF, model step -1
  unit: BW
  value: 3.0
  tolerance: 0.5
  source:
    where: 4.2 Experiments vs. model
    quote: The peak horizontal and vertical GRFs amount to 0.5 BW and 3 BW respectively, in both experiments and
      simulations
  data: simulation
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'model_value', quantity='peak_grf_z_bw', experiment_condition='V0',
    model_step=-1)
  figures:
  - compare_grf
- id: d.perturbed.peak_grf_z.V10
  section: 4.2 Experiments vs. model
  quantity: peak vertical GRF, step 0, V10
  unit: BW
  value: 3.5
  tolerance: 0.05
  source:
    where: 4.2 Experiments vs. model
    quote: The peak vertical GRF of the -10 cm step-down perturbation case is 3.5 BW for the V10 condition and 4
      BW for the C10 condition, whereas it is 4 BW for the simulation.
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='peak_grf_z_bw', experiment_condition='V10',
    model_step=0)
  figures:
  - compare_grf
- id: d.perturbed.peak_grf_z.C10
  section: 4.2 Experiments vs. model
  quantity: peak vertical GRF, step 0, C10
  unit: BW
  value: 4.0
  tolerance: 0.5
  source:
    where: 4.2 Experiments vs. model
    quote: The peak vertical GRF of the -10 cm step-down perturbation case is 3.5 BW for the V10 condition and 4
      BW for the C10 condition, whereas it is 4 BW for the simulation.
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='peak_grf_z_bw', experiment_condition='C10',
    model_step=0)
  figures:
  - compare_grf
- id: d.perturbed.peak_grf_z.model
  section: 4.2 Experiments vs. model
  quantity: peak vertical GRF, model step 0
  unit: BW
  value: 4.0
  tolerance: 0.5
  source:
    where: 4.2 Experiments vs. model
    quote: The peak vertical GRF of the -10 cm step-down perturbation case is 3.5 BW for the V10 condition and 4
      BW for the C10 condition, whereas it is 4 BW for the simulation.
  data: simulation
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'model_value', quantity='peak_grf_z_bw', experiment_condition='V10',
    model_step=0)
  figures:
  - compare_grf
- id: d.perturbed.peak_grf_x.V10
  section: 4.2 Experiments vs. model
  quantity: peak horizontal GRF, step 0, V10
  unit: BW
  value: 0.5
  tolerance: 0.05
  source:
    where: 4.2 Experiments vs. model
    quote: The experiments have a peak horizontal GRF magnitude of 0.5 BW, which remains the same for all perturbation
      conditions. In contrast, the peak horizontal GRF increases up to 1 BW in simulations.
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='peak_grf_x_bw', experiment_condition='V10',
    model_step=0)
  figures:
  - compare_grf
- id: d.perturbed.peak_grf_x.C10
  section: 4.2 Experiments vs. model
  quantity: peak horizontal GRF, step 0, C10
  unit: BW
  value: 0.5
  tolerance: 0.05
  source:
    where: 4.2 Experiments vs. model
    quote: The experiments have a peak horizontal GRF magnitude of 0.5 BW, which remains the same for all perturbation
      conditions. In contrast, the peak horizontal GRF increases up to 1 BW in simulations.
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='peak_grf_x_bw', experiment_condition='C10',
    model_step=0)
  figures:
  - compare_grf
- id: d.perturbed.peak_grf_x.model
  section: 4.2 Experiments vs. model
  quantity: peak horizontal GRF, model steps 0 and 1, largest
  unit: BW
  value: 1.0
  tolerance: 0.5
  source:
    where: 4.2 Experiments vs. model
    quote: The experiments have a peak horizontal GRF magnitude of 0.5 BW, which remains the same for all perturbation
      conditions. In contrast, the peak horizontal GRF increases up to 1 BW in simulations.
  data: simulation
  outputs:
  - results/tables/exp_vs_model.csv
  expr: max([cell('results/tables/exp_vs_model.csv', 'model_value', quantity='peak_grf_x_bw', experiment_condition='V10',
    model_step=0), cell('results/tables/exp_vs_model.csv', 'model_value', quantity='peak_grf_x_bw', experiment_condition='V10',
    model_step=1)])
  figures:
  - compare_grf
- id: d.level.impulse_brake_x.exp
  section: 4.2 Experiments vs. model
  quantity: horizontal braking impulse (magnitude), V0
  unit: '1'
  value: 0.1
  tolerance: 0.05
  source:
    where: 4.2 Experiments vs. model
    quote: The normalized horizontal impulses for both braking and propulsion intervals are the same at 0.1, while
      the normalized net vertical impulse in experiments are 15 % higher than in simulation.
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='impulse_brake_x_norm', experiment_condition='V0',
    model_step=-1)
- id: d.level.impulse_prop_x.exp
  section: 4.2 Experiments vs. model
  quantity: horizontal propulsion impulse, V0
  unit: '1'
  value: 0.1
  tolerance: 0.05
  source:
    where: 4.2 Experiments vs. model
    quote: The normalized horizontal impulses for both braking and propulsion intervals are the same at 0.1, while
      the normalized net vertical impulse in experiments are 15 % higher than in simulation.
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='impulse_prop_x_norm', experiment_condition='V0',
    model_step=-1)
- id: d.level.impulse_brake_x.model
  section: 4.2 Experiments vs. model
  quantity: horizontal braking impulse (magnitude), model step -1
  unit: '1'
  value: 0.1
  tolerance: 0.05
  source:
    where: 4.2 Experiments vs. model
    quote: The normalized horizontal impulses for both braking and propulsion intervals are the same at 0.1, while
      the normalized net vertical impulse in experiments are 15 % higher than in simulation.
  data: simulation
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'model_value', quantity='impulse_brake_x_norm', experiment_condition='V0',
    model_step=-1)
- id: d.level.impulse_prop_x.model
  section: 4.2 Experiments vs. model
  quantity: horizontal propulsion impulse, model step -1
  unit: '1'
  value: 0.1
  tolerance: 0.05
  source:
    where: 4.2 Experiments vs. model
    quote: The normalized horizontal impulses for both braking and propulsion intervals are the same at 0.1, while
      the normalized net vertical impulse in experiments are 15 % higher than in simulation.
  data: simulation
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'model_value', quantity='impulse_prop_x_norm', experiment_condition='V0',
    model_step=-1)
- id: d.level.impulse_z.exp_over_model
  section: 4.2 Experiments vs. model
  quantity: net vertical impulse, V0 over model step -1, excess
  unit: '%'
  value: 15.0
  tolerance: 0.5
  source:
    where: 4.2 Experiments vs. model
    quote: The normalized horizontal impulses for both braking and propulsion intervals are the same at 0.1, while
      the normalized net vertical impulse in experiments are 15 % higher than in simulation.
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: 100.0 * (cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='impulse_z_norm', experiment_condition='V0',
    model_step=-1) / cell('results/tables/exp_vs_model.csv', 'model_value', quantity='impulse_z_norm', experiment_condition='V0',
    model_step=-1) - 1.0)
- id: d.impulse_z.model.step0
  section: 4.2 Experiments vs. model
  quantity: net vertical impulse, model step 0
  unit: '1'
  value: 1.46
  tolerance: 0.005
  source:
    where: 4.2 Experiments vs. model
    quote: the simulation predicts higher normalized net vertical impulse values of 1.46 at step 0 and 1.36 at step
      1, as opposed to 1.31 for the V10 condition and 1.18 for C10 condition in experiments
  data: simulation
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'model_value', quantity='impulse_z_norm', experiment_condition='V10',
    model_step=0)
  figures:
  - sim_grf_impulses
- id: d.impulse_z.model.step1
  section: 4.2 Experiments vs. model
  quantity: net vertical impulse, model step 1
  unit: '1'
  value: 1.36
  tolerance: 0.005
  source:
    where: 4.2 Experiments vs. model
    quote: the simulation predicts higher normalized net vertical impulse values of 1.46 at step 0 and 1.36 at step
      1, as opposed to 1.31 for the V10 condition and 1.18 for C10 condition in experiments
  data: simulation
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'model_value', quantity='impulse_z_norm', experiment_condition='V10',
    model_step=1)
  figures:
  - sim_grf_impulses
  explanation: "the default controller is the controller scan's robust choice (issue 11; VP held at -180 deg, k_xdot0 = 0), which recovers all four drops; the settings that match the paper's step-1 numbers do not (results/tables/recovery_claims.csv); the appendix controller gives 1.360, 0.184 and 25.5 %"
- id: d.impulse_z.V10
  section: 4.2 Experiments vs. model
  quantity: net vertical impulse, step 0, V10
  unit: '1'
  value: 1.31
  tolerance: 0.005
  source:
    where: 4.2 Experiments vs. model
    quote: the simulation predicts higher normalized net vertical impulse values of 1.46 at step 0 and 1.36 at step
      1, as opposed to 1.31 for the V10 condition and 1.18 for C10 condition in experiments
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='impulse_z_norm', experiment_condition='V10',
    model_step=0)
- id: d.impulse_z.C10
  section: 4.2 Experiments vs. model
  quantity: net vertical impulse, step 0, C10
  unit: '1'
  value: 1.18
  tolerance: 0.005
  source:
    where: 4.2 Experiments vs. model
    quote: the simulation predicts higher normalized net vertical impulse values of 1.46 at step 0 and 1.36 at step
      1, as opposed to 1.31 for the V10 condition and 1.18 for C10 condition in experiments
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='impulse_z_norm', experiment_condition='C10',
    model_step=0)
- id: d.impulse_brake_x.C10
  section: 4.2 Experiments vs. model
  quantity: horizontal braking impulse (magnitude), step 0, C10
  unit: '1'
  value: 0.04
  tolerance: 0.005
  source:
    where: 4.2 Experiments vs. model
    quote: while in the C10 condition they decrease to 0.04 for breaking and 0.06 for propulsion
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='impulse_brake_x_norm', experiment_condition='C10',
    model_step=0)
- id: d.impulse_prop_x.C10
  section: 4.2 Experiments vs. model
  quantity: horizontal propulsion impulse, step 0, C10
  unit: '1'
  value: 0.06
  tolerance: 0.005
  source:
    where: 4.2 Experiments vs. model
    quote: while in the C10 condition they decrease to 0.04 for breaking and 0.06 for propulsion
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='impulse_prop_x_norm', experiment_condition='C10',
    model_step=0)
- id: d.impulse_brake_x.model.step0
  section: 4.2 Experiments vs. model
  quantity: horizontal braking impulse (magnitude), model step 0
  unit: '1'
  value: 0.15
  tolerance: 0.005
  source:
    where: 4.2 Experiments vs. model
    quote: In particular for a step-down perturbation of -10 cm, the normalized braking impulse increases to 0.15
      at step 0 and 0.18 at step 1, whereas for propulsion it increases to 0.15 and 0.12.
  data: simulation
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'model_value', quantity='impulse_brake_x_norm', experiment_condition='V10',
    model_step=0)
  figures:
  - sim_grf_impulses
- id: d.impulse_brake_x.model.step1
  section: 4.2 Experiments vs. model
  quantity: horizontal braking impulse (magnitude), model step 1
  unit: '1'
  value: 0.18
  tolerance: 0.005
  source:
    where: 4.2 Experiments vs. model
    quote: In particular for a step-down perturbation of -10 cm, the normalized braking impulse increases to 0.15
      at step 0 and 0.18 at step 1, whereas for propulsion it increases to 0.15 and 0.12.
  data: simulation
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'model_value', quantity='impulse_brake_x_norm', experiment_condition='V10',
    model_step=1)
  figures:
  - sim_grf_impulses
  explanation: "the default controller is the controller scan's robust choice (issue 11; VP held at -180 deg, k_xdot0 = 0), which recovers all four drops; the settings that match the paper's step-1 numbers do not (results/tables/recovery_claims.csv); the appendix controller gives 1.360, 0.184 and 25.5 %"
- id: d.impulse_prop_x.model.step0
  section: 4.2 Experiments vs. model
  quantity: horizontal propulsion impulse, model step 0
  unit: '1'
  value: 0.15
  tolerance: 0.005
  source:
    where: 4.2 Experiments vs. model
    quote: In particular for a step-down perturbation of -10 cm, the normalized braking impulse increases to 0.15
      at step 0 and 0.18 at step 1, whereas for propulsion it increases to 0.15 and 0.12.
  data: simulation
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'model_value', quantity='impulse_prop_x_norm', experiment_condition='V10',
    model_step=0)
  explanation: 'cause not known: the braking impulse of step 0 agrees (0.15), the propulsion impulse is larger in
    vprun; the net horizontal impulse of step 0 is positive as the paper says'
  figures:
  - sim_grf_impulses
- id: d.impulse_prop_x.model.step1
  section: 4.2 Experiments vs. model
  quantity: horizontal propulsion impulse, model step 1
  unit: '1'
  value: 0.12
  tolerance: 0.005
  source:
    where: 4.2 Experiments vs. model
    quote: In particular for a step-down perturbation of -10 cm, the normalized braking impulse increases to 0.15
      at step 0 and 0.18 at step 1, whereas for propulsion it increases to 0.15 and 0.12.
  data: simulation
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'model_value', quantity='impulse_prop_x_norm', experiment_condition='V10',
    model_step=1)
  figures:
  - sim_grf_impulses
- id: d.leg_angle.level
  section: 4.2 Experiments vs. model
  quantity: leg angle at touch-down, base gait
  unit: deg
  value: 66.0
  tolerance: 0.5
  source:
    where: 4.2 Experiments vs. model
    quote: However, we observe with 66 deg a 9 deg steeper angle of attack in the simulations for level running
      than it was reported for V0
  data: simulation
  outputs:
  - results/sim/base_gait.nc
  expr: float(nc('results/sim/base_gait.nc', 'theta_l_td_deg'))
- id: d.leg_angle.perturbed
  section: 4.2 Experiments vs. model
  quantity: leg angle at touch-down, model step 0, -10 cm
  unit: deg
  value: 66.0
  tolerance: 0.5
  source:
    where: 4.2 Experiments vs. model
    quote: On the other hand, in the perturbed condition the angle of attack is with 66 deg nearly the same in the
      simulation and C10
  data: simulation
  outputs:
  - results/sim/stepdown.nc
  expr: float(nc('results/sim/stepdown.nc', 'theta_l_td_deg', dz=-0.1, step=0))
- id: d.ke_drop.V10
  section: 4.2 Experiments vs. model
  quantity: kinetic-energy drop in stance, step 0, V10
  unit: '%'
  value: 9.0
  tolerance: 0.5
  source:
    where: 4.2 Experiments vs. model
    quote: Human experiments show a drop in kinetic energy of 9 % for V10, 3 % for C10. The simulation shows a drop
      in kinetic energy of about 25 % for step 0 and step 1.
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='kinetic_energy_drop_pct', experiment_condition='V10',
    model_step=0)
  figures:
  - compare_kinetic_energy_se
- id: d.ke_drop.C10
  section: 4.2 Experiments vs. model
  quantity: kinetic-energy drop in stance, step 0, C10
  unit: '%'
  value: 3.0
  tolerance: 0.5
  source:
    where: 4.2 Experiments vs. model
    quote: Human experiments show a drop in kinetic energy of 9 % for V10, 3 % for C10. The simulation shows a drop
      in kinetic energy of about 25 % for step 0 and step 1.
  data: experiment
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'experiment_value', quantity='kinetic_energy_drop_pct', experiment_condition='C10',
    model_step=0)
  figures:
  - compare_kinetic_energy_se
- id: d.ke_drop.model.step0
  section: 4.2 Experiments vs. model
  quantity: kinetic-energy drop in stance, model step 0
  unit: '%'
  value: 25.0
  tolerance: 0.5
  source:
    where: 4.2 Experiments vs. model
    quote: Human experiments show a drop in kinetic energy of 9 % for V10, 3 % for C10. The simulation shows a drop
      in kinetic energy of about 25 % for step 0 and step 1.
  data: simulation
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'model_value', quantity='kinetic_energy_drop_pct', experiment_condition='V10',
    model_step=0)
  figures:
  - compare_kinetic_energy_se
- id: d.ke_drop.model.step1
  section: 4.2 Experiments vs. model
  quantity: kinetic-energy drop in stance, model step 1
  unit: '%'
  value: 25.0
  tolerance: 0.5
  source:
    where: 4.2 Experiments vs. model
    quote: Human experiments show a drop in kinetic energy of 9 % for V10, 3 % for C10. The simulation shows a drop
      in kinetic energy of about 25 % for step 0 and step 1.
  data: simulation
  outputs:
  - results/tables/exp_vs_model.csv
  expr: cell('results/tables/exp_vs_model.csv', 'model_value', quantity='kinetic_energy_drop_pct', experiment_condition='V10',
    model_step=1)
  figures:
  - compare_kinetic_energy_se
  explanation: "the default controller is the controller scan's robust choice (issue 11; VP held at -180 deg, k_xdot0 = 0), which recovers all four drops; the settings that match the paper's step-1 numbers do not (results/tables/recovery_claims.csv); the appendix controller gives 1.360, 0.184 and 25.5 %"
- id: c.vp_below_com
  section: 5 Conclusion
  quantity: mean VPz of step 0, 90 % dataset (≈ -30 cm)
  unit: cm
  value: -30.0
  tolerance: 5.0
  source:
    where: 5 Conclusion
    quote: the ground reaction forces focus around a point that is -30 cm below the center of mass (CoM) for the
      human running at 5 m/s
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: mean([cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_90', step=0, condition='V0'),
    cell('results/tables/table1_vp_statistics.csv', 'mean', variable='vp_z_90', step=0, condition='V10'), cell('results/tables/table1_vp_statistics.csv',
    'mean', variable='vp_z_90', step=0, condition='C10')])
- id: c.vpz_no_change.p
  section: 5 Conclusion
  quantity: rm-ANOVA p of VPz 90 %, step 0 (not significant)
  unit: '1'
  low: 0.05
  tolerance: 0.0
  source:
    where: 5 Conclusion
    quote: The VP position does not change significantly when stepping down a visible or camouflaged drop of -10
      cm.
  data: experiment
  outputs:
  - results/tables/table1_vp_statistics.csv
  expr: cell('results/tables/table1_vp_statistics.csv', 'p_value', variable='vp_z_90', step=0, condition='V0')
- id: tA1.chosen.mass_kg
  section: A.1 TSLIP model parameters
  quantity: Table A1, mass m, chosen
  unit: kg
  value: 80.0
  tolerance: 0.5
  source:
    where: Table A1 (tab:ModelPrm), column Chosen
    quote: mass m kg 60-80 80
  data: parameter
  outputs:
  - results/sim/base_gait.nc
  expr: 1 * float(ncjson('results/sim/base_gait.nc', 'model_parameters', 'mass_kg'))
  figures:
  - tslip_model
- id: tA1.chosen.inertia_kgm2
  section: A.1 TSLIP model parameters
  quantity: Table A1, moment of inertia J, chosen
  unit: kg m²
  value: 5.0
  tolerance: 0.5
  source:
    where: Table A1 (tab:ModelPrm), column Chosen
    quote: moment of inertia J kg m^2 5 5
  data: parameter
  outputs:
  - results/sim/base_gait.nc
  expr: 1 * float(ncjson('results/sim/base_gait.nc', 'model_parameters', 'inertia_kgm2'))
  figures:
  - tslip_model
- id: tA1.chosen.stiffness_n_per_m
  section: A.1 TSLIP model parameters
  quantity: Table A1, leg stiffness k, chosen
  unit: kN/m
  value: 18.0
  tolerance: 0.5
  source:
    where: Table A1 (tab:ModelPrm), column Chosen
    quote: leg stiffness k kN/m 16-26 18
  data: parameter
  outputs:
  - results/sim/base_gait.nc
  expr: 0.001 * float(ncjson('results/sim/base_gait.nc', 'model_parameters', 'stiffness_n_per_m'))
  figures:
  - tslip_model
- id: tA1.chosen.leg_length_m
  section: A.1 TSLIP model parameters
  quantity: Table A1, leg length l, chosen
  unit: m
  value: 1.0
  tolerance: 0.5
  source:
    where: Table A1 (tab:ModelPrm), column Chosen
    quote: leg length l m 1 1
  data: parameter
  outputs:
  - results/sim/base_gait.nc
  expr: 1 * float(ncjson('results/sim/base_gait.nc', 'model_parameters', 'leg_length_m'))
  figures:
  - tslip_model
- id: tA1.chosen.hip_to_com_m
  section: A.1 TSLIP model parameters
  quantity: Table A1, distance hip-CoM r_HC, chosen
  unit: m
  value: 0.1
  tolerance: 0.05
  source:
    where: Table A1 (tab:ModelPrm), column Chosen
    quote: dist. Hip-CoM r_HC m 0.1 0.1
  data: parameter
  outputs:
  - results/sim/base_gait.nc
  expr: 1 * float(ncjson('results/sim/base_gait.nc', 'model_parameters', 'hip_to_com_m'))
  figures:
  - tslip_model
- id: tA1.literature.mass_kg
  section: A.1 TSLIP model parameters
  quantity: 'Table A1, mass m: our value within the literature range'
  unit: kg
  low: 60.0
  high: 80.0
  tolerance: 0.5
  source:
    where: Table A1 (tab:ModelPrm), column Literature
    quote: mass m kg 60-80 80
  data: parameter
  outputs:
  - results/sim/base_gait.nc
  expr: 1 * float(ncjson('results/sim/base_gait.nc', 'model_parameters', 'mass_kg'))
  figures:
  - tslip_model
- id: tA1.literature.inertia_kgm2
  section: A.1 TSLIP model parameters
  quantity: 'Table A1, moment of inertia J: our value within the literature range'
  unit: kg m²
  low: 5.0
  high: 5.0
  tolerance: 0.5
  source:
    where: Table A1 (tab:ModelPrm), column Literature
    quote: moment of inertia J kg m^2 5 5
  data: parameter
  outputs:
  - results/sim/base_gait.nc
  expr: 1 * float(ncjson('results/sim/base_gait.nc', 'model_parameters', 'inertia_kgm2'))
  figures:
  - tslip_model
- id: tA1.literature.stiffness_n_per_m
  section: A.1 TSLIP model parameters
  quantity: 'Table A1, leg stiffness k: our value within the literature range'
  unit: kN/m
  low: 16.0
  high: 26.0
  tolerance: 0.5
  source:
    where: Table A1 (tab:ModelPrm), column Literature
    quote: leg stiffness k kN/m 16-26 18
  data: parameter
  outputs:
  - results/sim/base_gait.nc
  expr: 0.001 * float(ncjson('results/sim/base_gait.nc', 'model_parameters', 'stiffness_n_per_m'))
  figures:
  - tslip_model
- id: tA1.literature.leg_length_m
  section: A.1 TSLIP model parameters
  quantity: 'Table A1, leg length l: our value within the literature range'
  unit: m
  low: 1.0
  high: 1.0
  tolerance: 0.5
  source:
    where: Table A1 (tab:ModelPrm), column Literature
    quote: leg length l m 1 1
  data: parameter
  outputs:
  - results/sim/base_gait.nc
  expr: 1 * float(ncjson('results/sim/base_gait.nc', 'model_parameters', 'leg_length_m'))
  figures:
  - tslip_model
- id: tA1.literature.hip_to_com_m
  section: A.1 TSLIP model parameters
  quantity: 'Table A1, distance hip-CoM r_HC: our value within the literature range'
  unit: m
  low: 0.1
  high: 0.1
  tolerance: 0.05
  source:
    where: Table A1 (tab:ModelPrm), column Literature
    quote: dist. Hip-CoM r_HC m 0.1 0.1
  data: parameter
  outputs:
  - results/sim/base_gait.nc
  expr: 1 * float(ncjson('results/sim/base_gait.nc', 'model_parameters', 'hip_to_com_m'))
  figures:
  - tslip_model
- id: tA1.literature.leg_angle_td
  section: A.1 TSLIP model parameters
  quantity: 'Table A1, leg angle at TD: our base-gait value within the literature range'
  unit: deg
  low: 71.0
  high: 78.0
  tolerance: 0.5
  source:
    where: Table A1 (tab:ModelPrm), column Literature
    quote: leg angle at TD theta_L^TD (deg) 78-71 f_H(xdot)
  data: simulation
  outputs:
  - results/sim/base_gait.nc
  expr: float(nc('results/sim/base_gait.nc', 'theta_l_td_deg'))
  explanation: the paper's own base gait has 66 deg (Table 2), also outside the literature range it cites; the leg
    angle comes out of the gait search
  figures:
  - tslip_model
- id: a2.k_xdot.dz10
  section: A.2 Controller
  quantity: leg-angle gain k_xdot at -10 cm
  unit: '1'
  value: 0.25
  tolerance: 0.005
  source:
    where: A.2 Controller
    quote: The leg angle control coefficients (k_xdot, k_xdot0) in eq. (3) are decreased from (0.25, 0.5 k_xdot)
      to (0.2, 0.3 k_xdot), as the step-down height is increased from -10 cm to -40 cm.
  data: parameter
  outputs:
  - results/sim/stepdown.nc
  expr: float(ncjson('results/sim/stepdown.nc', 'controller_per_dz', '-0.10', 'k_xdot'))
  figures:
  - controller_flowchart
- id: a2.k_xdot0_ratio.dz10
  section: A.2 Controller
  quantity: leg-angle gain ratio k_xdot0 / k_xdot at -10 cm
  unit: '1'
  value: 0.5
  tolerance: 0.05
  source:
    where: A.2 Controller
    quote: The leg angle control coefficients (k_xdot, k_xdot0) in eq. (3) are decreased from (0.25, 0.5 k_xdot)
      to (0.2, 0.3 k_xdot), as the step-down height is increased from -10 cm to -40 cm.
  data: parameter
  outputs:
  - results/sim/stepdown.nc
  expr: float(ncjson('results/sim/stepdown.nc', 'controller_per_dz', '-0.10', 'k_xdot0')) / float(ncjson('results/sim/stepdown.nc',
    'controller_per_dz', '-0.10', 'k_xdot'))
  figures:
  - controller_flowchart
  explanation: "the default controller sets k_xdot0 = 0 (issue 11, the controller scan's robust choice); the appendix's ratios 0.5 and 0.3 recover only drops down to 0.22 m (results/sim/max_drop.nc)"
- id: a2.k_xdot.dz40
  section: A.2 Controller
  quantity: leg-angle gain k_xdot at -40 cm
  unit: '1'
  value: 0.2
  tolerance: 0.05
  source:
    where: A.2 Controller
    quote: The leg angle control coefficients (k_xdot, k_xdot0) in eq. (3) are decreased from (0.25, 0.5 k_xdot)
      to (0.2, 0.3 k_xdot), as the step-down height is increased from -10 cm to -40 cm.
  data: parameter
  outputs:
  - results/sim/stepdown.nc
  expr: float(ncjson('results/sim/stepdown.nc', 'controller_per_dz', '-0.40', 'k_xdot'))
  figures:
  - controller_flowchart
- id: a2.k_xdot0_ratio.dz40
  section: A.2 Controller
  quantity: leg-angle gain ratio k_xdot0 / k_xdot at -40 cm
  unit: '1'
  value: 0.3
  tolerance: 0.05
  source:
    where: A.2 Controller
    quote: The leg angle control coefficients (k_xdot, k_xdot0) in eq. (3) are decreased from (0.25, 0.5 k_xdot)
      to (0.2, 0.3 k_xdot), as the step-down height is increased from -10 cm to -40 cm.
  data: parameter
  outputs:
  - results/sim/stepdown.nc
  expr: float(ncjson('results/sim/stepdown.nc', 'controller_per_dz', '-0.40', 'k_xdot0')) / float(ncjson('results/sim/stepdown.nc',
    'controller_per_dz', '-0.40', 'k_xdot'))
  figures:
  - controller_flowchart
  explanation: "the default controller sets k_xdot0 = 0 (issue 11, the controller scan's robust choice); the appendix's ratios 0.5 and 0.3 recover only drops down to 0.22 m (results/sim/max_drop.nc)"
