"""The reproduction report: the paper's numbers (config/paper_claims.yaml) beside the pipeline's.

:mod:`.claims` reads the registry, :mod:`.evaluate` computes our number and a status per claim,
:mod:`.render` writes the CSV, Markdown, LaTeX and HTML renderings.

:mod:`.evaluate` (numpy, pandas, xarray) is imported on first use of one of its names here, so that
the workflow reads the registry and :data:`PAPER_FIGURES` at parse time without loading them.
"""

from vprun.reproduction.claims import SECTIONS, Claim, ClaimsError, load_claims

__all__ = [
    "SECTIONS",
    "STATUSES",
    "Claim",
    "ClaimsError",
    "load_claims",
    "evaluate_claims",
    "summary_line",
    "PAPER_FIGURES",
]

#: results/figures/<name> -> the paper figure it rebuilds, in the paper's own numbering (order of the
#: figures in the paper: 1 set-up, 2 TSLIP model, 3 GRF vectors, 4 VPz and R², 5 mean GRF, 6 leg/hip
#: energy, 7 gaits over the drops, 8 GRF and impulses, 9-11 experiment vs. model; appendix A1
#: controller, A2 energies of all drops, A3/A4 horizontal/vertical GRF of all drops, A5/A6 the s.d.
#: versions, A7 GRF experiment vs. model). Figure 1 (a photograph of the set-up) has no data to rebuild.
PAPER_FIGURES: dict[str, str] = {
    "tslip_model": "Paper figure 2: the TSLIP model with a VP below the CoM, drawn from the model parameters",
    "exp_grf_vectors": "Paper figure 3: GRF vectors and the VP of step 0, V0 and C10",
    "exp_vp_by_condition": "Paper figure 4: VPz and R² of step 0 by condition",
    "exp_grf_mean": "Paper figure 5: mean GRF of step 0 by condition",
    "sim_energy": "Paper figures 6 and A2: leg spring, damper and hip energy per step, all drops",
    "sim_trajectories": "Paper figure 7: gaits over the drops, GRF vectors and VP positions",
    "sim_grf_impulses": "Paper figures 8, A3 and A4: GRF and net impulses per step, all drops",
    "compare_com_states_se": "Paper figure 9: CoM height, velocity and trunk angle, experiment vs. model (± s.e.)",
    "compare_kinetic_energy_se": "Paper figure 10: CoM kinetic energy, experiment vs. model (± s.e.)",
    "compare_potential_energy_se": "Paper figure 11: CoM potential energy, experiment vs. model (± s.e.)",
    "controller_flowchart": "Paper figure A1: the leg-angle and VP-angle controllers",
    "compare_com_states_sd": "Paper figure A5: CoM states, experiment vs. model (± s.d.)",
    "compare_energy_sd": "Paper figure A6: CoM energies, experiment vs. model (± s.d.)",
    "compare_grf": "Paper figure A7: GRF of experiment step 0 and model steps -1, 0, 1",
    "sim_kvp_scan": "Not a paper figure: vprun's scan of the VP-angle controller (recovery per gain)",
    "sim_sweep": "Not a paper figure: vprun's parameter sweep (recovery per drop and gain)",
}


_EVALUATE_NAMES = ("STATUSES", "evaluate_claims", "summary_line")


def __getattr__(name: str):
    if name in _EVALUATE_NAMES:
        from vprun.reproduction import evaluate

        return getattr(evaluate, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
