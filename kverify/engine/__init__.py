"""Layer 5: the Look-Compute-Move execution engine (docs/engine.md).

* :mod:`.model` -- the model of a run is a :class:`~kverify.models.spec.ModelSpec`; schedulers.
* :mod:`.frames` -- local frames chosen by the adversary.
* :mod:`.snapshot` -- Look: visibility and local coordinates.
* :mod:`.state` -- the frozen, hashable engine state.
* :mod:`.semantics` -- :class:`Event`, :class:`System` (``enabled_events``, ``apply``).
* :mod:`.safety` -- exact collision checks.
* :mod:`.adversary` -- seeded random and scripted adversaries.
* :mod:`.run` -- :func:`simulate` and the trace it records; :mod:`.trace` -- :func:`replay`.
* :mod:`.exact` -- compaction of exact positions, DAG sizes and degrees.
"""

from __future__ import annotations

from .adversary import RandomAdversary, ScriptedAdversary
from .frames import FLIP, IDENTITY, Frame, frame_family, random_frame
from .schedulers import SCHEDULERS, ModelSpec, model_spec
from .simulation import RunResult, goal_key, run_system, simulate
from .semantics import Event, SemanticsError, Step, System, apply, enabled_events
from .snapshot import take_snapshot
from .state import RobotState, State
from .replay import ReplayResult, load_trace, replay

__all__ = ["ModelSpec", "model_spec", "SCHEDULERS", "Frame", "IDENTITY", "FLIP", "frame_family", "random_frame",
           "RobotState", "State", "Event", "Step", "System", "SemanticsError", "apply",
           "enabled_events", "take_snapshot", "RandomAdversary", "ScriptedAdversary",
           "RunResult", "simulate", "run_system", "goal_key", "ReplayResult", "load_trace",
           "replay"]
