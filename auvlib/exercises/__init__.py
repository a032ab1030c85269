"""Checkers for the book's exercises: the student writes a function or a number, a checker says
pass or fail and gives a hint (the pattern of Tedrake's *Underactuated Robotics* exercises).

Every ``check_*`` function

- takes the student's answer (a function, a number, or a pair of numbers) and ``verbose``;
- compares it with a reference computed in this module, on fixed, seeded test cases: the closed
  forms of the thesis's equations, or the library functions that the chapters use;
- prints one clear message ("Exercise 3.2 passed." or "Exercise 3.2 not passed yet: ...",
  followed by a hint) when ``verbose`` is true (the default), and returns a
  :class:`CheckResult`;
- never raises: an answer that is still the skeleton (``None``), that raises, or that returns the
  wrong shape or a non-finite number is reported as a failed check with a hint, so no traceback
  reaches the book.

The hints name the usual mistakes: a checker recognises, for example, a transposed rotation, a
sign flipped by a mirror image, a value in degrees where radians were asked, or a forgotten
factor, and says so. :data:`EXERCISES` lists every exercise (id, title, chapter, kind, checker);
the tests run each checker against the book's reference solutions and against wrong answers.

The chapter-4 references are written out here from (4.9) and the rigid-rotation kinematics of a
circle, independently of :mod:`auvlib.formation`.
"""

from . import appendix_a, chapter3, chapter4, core, hardware
from .appendix_a import (
    A3_THRUST,
    A5_SPEED,
    A6_RUDDER,
    A6_THRUST,
    check_J1,
    check_J2,
    check_steady_speed,
    check_sway_yaw_matrix,
    check_turning_radius,
    check_unstable_eigenvalue,
)
from .chapter3 import (
    SteadyTurn,
    check_beta_zero_crossing,
    check_error_rates,
    check_rudder_command,
    check_steady_turn_rudder,
    check_v4_rate,
    check_virtual_target_rate,
    check_virtual_yaw_rate,
    steady_turn,
)
from .chapter4 import (
    check_desired_point,
    check_follower_speed,
    check_outer_follower_speed,
    check_sideslip_rate,
    check_triangle_angles,
)
from .core import EXERCISES, TEXT_WIDTH, CheckResult, Exercise, exercises_of
from .hardware import (
    H2_DEPTH,
    H3_SPEED,
    H_CD,
    H_DIAMETER,
    H_ENERGY_WH,
    H_ETA,
    H_HOTEL_W,
    H_RHO,
    check_endurance,
    check_myring_volume,
    check_pressure_range,
    check_range_optimal_speed,
)

__all__ = [
    "appendix_a",
    "chapter3",
    "chapter4",
    "core",
    "hardware",
    "EXERCISES",
    "A6_THRUST",
    "A6_RUDDER",
    "H_ENERGY_WH",
    "H_HOTEL_W",
    "H_RHO",
    "H_CD",
    "H_DIAMETER",
    "H_ETA",
    "H3_SPEED",
    "TEXT_WIDTH",
    "CheckResult",
    "Exercise",
    "exercises_of",
    "check_J1",
    "check_J2",
    "A3_THRUST",
    "check_steady_speed",
    "check_sway_yaw_matrix",
    "A5_SPEED",
    "check_unstable_eigenvalue",
    "check_turning_radius",
    "check_error_rates",
    "check_virtual_target_rate",
    "check_beta_zero_crossing",
    "SteadyTurn",
    "steady_turn",
    "check_steady_turn_rudder",
    "check_virtual_yaw_rate",
    "check_rudder_command",
    "check_v4_rate",
    "check_desired_point",
    "check_triangle_angles",
    "check_follower_speed",
    "check_outer_follower_speed",
    "check_sideslip_rate",
    "check_myring_volume",
    "H2_DEPTH",
    "check_pressure_range",
    "check_endurance",
    "check_range_optimal_speed",
]
