"""Step-size control of scipy's DOP853, shared by the project's two compiled DOP853 integrators.

The TSLIP stance integrator (:mod:`vprun.tslip.kernels`) and the synthetic runner's stance
integrator (:mod:`vprun.synthetic.dop853`) both step as ``scipy.integrate._ivp.rk.DOP853`` does:
a new step is the old one times ``SAFETY * err ** ERROR_EXPONENT``, clipped to
``[MIN_FACTOR, MAX_FACTOR]`` (no growth right after a rejection), with
``ERROR_EXPONENT = -1 / (error_estimator_order + 1)`` for DOP853's error estimator of order 7.
The Butcher tableau comes from scipy (``scipy.integrate._ivp.dop853_coefficients``); each
integrator lays it out for its own stage loop.
"""

from __future__ import annotations

from scipy.integrate._ivp import dop853_coefficients as _dop

__all__ = [
    "SAFETY",
    "MIN_FACTOR",
    "MAX_FACTOR",
    "ERROR_ESTIMATOR_ORDER",
    "ERROR_EXPONENT",
    "E3_WEIGHT",
    "N_STAGES",
    "N_STAGES_EXTENDED",
    "INTERPOLATOR_POWER",
]

SAFETY = 0.9
MIN_FACTOR = 0.2
MAX_FACTOR = 10.0
ERROR_ESTIMATOR_ORDER = 7
ERROR_EXPONENT = -1.0 / (ERROR_ESTIMATOR_ORDER + 1)
#: Weight of the 3rd-order error estimate in DOP853's combined error norm (Hairer's ``0.01``).
E3_WEIGHT = 0.01
N_STAGES = _dop.N_STAGES  # 12
N_STAGES_EXTENDED = _dop.N_STAGES_EXTENDED  # 16: 3 extra stages for the continuous extension
INTERPOLATOR_POWER = _dop.INTERPOLATOR_POWER  # 7
