"""The method-of-multiple-scales slow flow (paper Eq. 33, in the form of physics.md §4).

Laid out as scipy lays out ``integrate/_ivp``, one concept per module:

- :mod:`~vivgym.physics.slowflow.structure` — the structural mode the flow is built about, and
  its branch-tracked frequency under retuning;
- :mod:`~vivgym.physics.slowflow.coefficients` — the coefficients (modal mass, damping,
  effective cubic stiffness, couplings) and their packed vector;
- :mod:`~vivgym.physics.slowflow.equations` — the right-hand sides (rotating frame, wake frame
  with its Jacobian, polar form of Eq. 33 with its Jacobian);
- one integrator per file: :mod:`~vivgym.physics.slowflow.dopri` (Dormand–Prince 5(4)),
  :mod:`~vivgym.physics.slowflow.rosenbrock` (A-stable Rosenbrock, wake frame),
  :mod:`~vivgym.physics.slowflow.etd` (ETDRK4, the environments' integrator), and
  :mod:`~vivgym.physics.slowflow.integrate` (time responses: frame and method chosen);
- :mod:`~vivgym.physics.slowflow.steady` — steady states: frequency-response curves by exact
  parametrisation, stability, and the linearised tail of a settling integration.

Shared linear algebra is in :mod:`vivgym.physics.linalg`. The names below are re-exported here.
"""

from vivgym.physics.slowflow.coefficients import (
    SLOW_HEAD,
    WAKE_FORMS,
    SlowFlowCoefficients,
    absorber_amplitude,
    absorber_amplitudes,
    modal_sums,
    pack_slow_vector,
    slow_flow_coefficients,
    slow_vector_from_rom,
)
from vivgym.physics.slowflow.equations import (
    polar_jacobian,
    polar_rhs,
    rotating_rhs,
    slow_rhs,
    wake_frame_jacobian,
    wake_frame_rhs,
)
from vivgym.physics.slowflow.etd import advance_etd, advance_etd_batch
from vivgym.physics.slowflow.integrate import integrate_slow_flow
from vivgym.physics.slowflow.rosenbrock import advance_wake_frame
from vivgym.physics.slowflow.steady import (
    FrequencyResponse,
    frequency_response,
    settle_tail,
    states_at,
    trivial_stability,
)
from vivgym.physics.slowflow.structure import branch_frequency, structural_branch, structural_mode

__all__ = [
    "SLOW_HEAD",
    "WAKE_FORMS",
    "FrequencyResponse",
    "SlowFlowCoefficients",
    "absorber_amplitude",
    "absorber_amplitudes",
    "advance_etd",
    "advance_etd_batch",
    "advance_wake_frame",
    "branch_frequency",
    "frequency_response",
    "integrate_slow_flow",
    "modal_sums",
    "pack_slow_vector",
    "polar_jacobian",
    "polar_rhs",
    "rotating_rhs",
    "settle_tail",
    "slow_flow_coefficients",
    "slow_rhs",
    "slow_vector_from_rom",
    "states_at",
    "structural_branch",
    "structural_mode",
    "trivial_stability",
    "wake_frame_jacobian",
    "wake_frame_rhs",
]
