"""Formation control of N AUVs (thesis chapter 4): the followers' laws and the closed loop.

- :mod:`.backstepping`: the follower law of sec. 4.4, corrected (:class:`BacksteppingGains`);
- :mod:`.fuzzy`: the fuzzy follower of sec. 4.5 (:class:`FuzzySettings`), the FLC surfaces
  tabulated from :mod:`auvlib.fuzzy` and interpolated in the compiled loop;
- :mod:`.loop`: :func:`formation_loop`, one compiled closed loop over the leader (chapter 3's
  corrected law, or a virtual leader) and all followers, with failures and re-attachment; its
  parameter vector is :mod:`.vector`'s, its avoid-robot schema :mod:`.avoidance`'s
  (:class:`Avoidance`), its barrier safety filter :mod:`.safety`'s (:class:`SafetyFilter`);
  :mod:`.starts` gives its initial states and runs it; :mod:`.separation` runs seeded random
  starts per safety mode;
- :mod:`.scenarios`: the acceptance scenarios and Table 4.4's.

The steps V_1F -> V_4F as checkable claims are in :mod:`auvlib.derivations.formation`.

Shapes and the error space are in :mod:`auvlib.formation`; metrics in
:mod:`auvlib.metrics_formation`.
"""

from .avoidance import Avoidance
from .backstepping import FOLLOWER_STATES, BacksteppingGains, backstepping_law
from .fuzzy import FLCTable, FuzzySettings, interpolation_error, tabulate
from .loop import FormationSpec, LoopLayout, formation_loop, layout, leader_path, leader_speed
from .safety import SafetyFilter
from .starts import RUN_OPTIONS, default_leader_state, initial_state, run, scattered_start, track
from .vector import LAWS, LEADERS

__all__ = [
    "FOLLOWER_STATES",
    "LAWS",
    "LEADERS",
    "Avoidance",
    "BacksteppingGains",
    "FLCTable",
    "FormationSpec",
    "FuzzySettings",
    "LoopLayout",
    "backstepping_law",
    "default_leader_state",
    "formation_loop",
    "initial_state",
    "interpolation_error",
    "layout",
    "leader_path",
    "leader_speed",
    "RUN_OPTIONS",
    "SafetyFilter",
    "run",
    "scattered_start",
    "tabulate",
    "track",
]
