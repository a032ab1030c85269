"""Six degrees of freedom: the dynamics of the thesis's Appendix A, (A.1)-(A.10).

- :mod:`auvlib.sixdof.params`: the parameters of one vehicle (rigid body, hydrostatics, added
  mass, damping, lift, control, limits) and the block the compiled kernels read;
- :mod:`auvlib.sixdof.vehicles`: REMUS 100 (Prestero 2001) and INFANTE (Tables B.1/B.2);
- :mod:`auvlib.sixdof.model`: the matrix form (M_RB, C_RB, M_A, C_A, D, g, tau) and the compiled
  right-hand side;
- :mod:`auvlib.sixdof.energy`: kinetic and potential energy, dissipated power, the static
  attitude;
- :mod:`auvlib.sixdof.open_loop`: constant thrust, rudder and stern planes as a closed loop;
- :mod:`auvlib.sixdof.checks`: the consistency and physics checks (matrix form against kernel,
  the locked model against chapter 3's, the energy balance).

Controllers that fly the 6-DOF plant live in :mod:`auvlib.control` (depth autopilot, chapter 3's
laws on the 6-DOF plant).
"""

from . import checks, energy, model, open_loop, params, vehicles

__all__ = ["params", "vehicles", "model", "energy", "open_loop", "checks"]
