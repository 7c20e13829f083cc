"""The readings of Chapter 3 that change what an algorithm or a criterion does.

Each is a :class:`kverify.readings.Reading` registered at import; its passage, values and
default are written up in ``docs/interpretations.md`` (the section named in ``section``). The
default of each reading is kverify's behaviour before readings existed, so a run without
``--reading`` is unchanged.

* :data:`LINE46` -- Subprocedure 3.1 line 46 (``stay`` | ``drop-rk-term``);
* :data:`RHO_M1` -- rho of Section 3.2 for ``m = 1`` (``unit`` | ``undefined``);
* :data:`HALFPLANE` -- H_1, H_2 of Section 3.2 for fixed points on the y-axis (``open`` | ``closed``);
* :data:`OBSTACLES` -- Subprocedure 3.1 for a half-plane-restricted candidate, l.650
  (``closed`` | ``open``);
* :data:`I3_MOVE` -- AgreementOneAxis case 3 (I3) without an unsaturated fixed point in both
  half-planes (``as-2c`` | ``always``);
* :data:`FRAMES` -- the adversary's frames in simulations (``random`` scale per Look |
  ``fixed`` unit): not a passage of an algorithm but of the model (Section 1.2.3, no common unit
  of length), which decides whether the ``rho.m1=unit`` fallback is the same length for all.

Examples
--------
>>> from kverify.readings import Readings
>>> Readings.parse(["subproc-3.1.line46=drop-rk-term"]).get(LINE46)
'drop-rk-term'
>>> Readings().get(RHO_M1), Readings().get(FRAMES)
('unit', 'random')
"""

from __future__ import annotations

from ..readings import Reading, register

__all__ = ["LINE46", "RHO_M1", "HALFPLANE", "OBSTACLES", "FRAMES", "I3_MOVE",
           "CHAPTER3_READINGS", "EPOCH_START"]

_ALGOS = ("one-axis", "surplus", "slack", "kepf")

LINE46 = register(Reading(
    "subproc-3.1.line46", "3.4.4",
    "l.604-605: \"let r_k (not collinear with r_i and f_j) be the robot on C(f_u, rho) such that "
    "angle ... is the smallest. Since C(f_u, rho) is saturated, such a robot position always "
    "exists on it.\" (false for k = 1, and for k = 2 with both robots on the line r_i f_j)",
    values=("stay", "drop-rk-term"), default="stay",
    meaning={"stay": "no r_k: the step is undefined and the candidate stays (literal)",
             "drop-rk-term": "no r_k: line 47's minimum without its missing r_k term, i.e. half "
                             "the angle between r_i f_j and the tangent t^a (either tangent: "
                             "the adversary picks)"},
    scope=_ALGOS + ("thm-3.5.10", "thm-3.6.2", "thm-3.7.5", "lem-3.5.5"))).name

RHO_M1 = register(Reading(
    "rho.m1", "3.2",
    "l.394: \"rho_1 = minimum distance between two fixed points ... rho_2 = minimum distance "
    "between a fixed point f in (F \\ F_y) and the y-axis ... rho = 1/3 min(rho_1, rho_2)\" "
    "(both minima are over empty sets when m = 1)",
    values=("unit", "undefined"), default="unit",
    meaning={"unit": "rho = 1 in the observing robot's unit (a fallback, not in the text)",
             "undefined": "no radius: the algorithms stay, m = 1 instances are a gap"},
    scope=_ALGOS + ("def-3.2-radius", "thm-3.5.10", "thm-3.6.2", "thm-3.7.5"))).name

HALFPLANE = register(Reading(
    "halfplane.h1h2", "3.2",
    "l.388: \"Suppose H_1 and H_2 denote the two half-planes delimited by the y-axis.\" (open or "
    "closed; used for fixed points by Definition 3.4.1, AgreementOneAxis and TargetFPSelection)",
    values=("open", "closed"), default="open",
    meaning={"open": "a fixed point on the y-axis lies in neither half-plane",
             "closed": "a fixed point on the y-axis lies in both half-planes"},
    scope=_ALGOS + ("thm-3.5.10",))).name

OBSTACLES = register(Reading(
    "subproc-3.1.halfplane", "3.4.4",
    "l.650: \"A candidate robot will consider the tangent line and robot positions, which lie in "
    "its half-plane, while computing its destination point and movement path.\"",
    values=("closed", "open"), default="closed",
    meaning={"closed": "robots on the y-axis are obstacles of both half-planes",
             "open": "robots on the y-axis are ignored by a half-plane-restricted candidate"},
    scope=_ALGOS + ("thm-3.5.10",))).name

FRAMES = register(Reading(
    "frames.scale", "1.2.3",
    "Section 1.2.3: robots have no common unit of length; the text does not say whether the "
    "adversary may change a robot's unit from one Look to the next",
    values=("random", "fixed"), default="random",
    meaning={"random": "simulations draw a random scale (and flip) per Look",
             "fixed": "every Look uses the global unit (the model checker's frame family)"},
    scope=("thm-3.5.10", "thm-3.6.2", "thm-3.7.5", "def-3.2-radius"))).name

I3_MOVE = register(Reading(
    "agreement.i3-move", "3.4.1",
    "l.477: \"C(t) in I3 ... The robots decide to transform the configuration into an unbalanced "
    "configuration. The robots follow the same strategy as described in the case of a balanced "
    "I2 configuration with at least one unsaturated fixed point in both the half-planes and "
    "R_y(t) != empty (case 2(c))\" (whether the condition of 2(c) is part of the strategy)",
    values=("as-2c", "always"), default="as-2c",
    meaning={"as-2c": "the axis robot moves only when both half-planes have an unsaturated fixed "
                      "point, as in 2(c); otherwise no agreement and Algorithm 3.2 line 12",
             "always": "in I3 the topmost axis robot always moves (up, then aside)"},
    scope=_ALGOS + ("thm-3.6.2",))).name

CHAPTER3_READINGS = (LINE46, RHO_M1, HALFPLANE, OBSTACLES, FRAMES, I3_MOVE)
"""The names of the Chapter 3 readings, in the order the reports list them."""


EPOCH_START = register(Reading(
    "epochs.start", "3.5",
    "l.911: \"If a candidate robot does not have to pass through a saturated circle in order to "
    "reach the circle centered at its target fixed point, then it would reach the circle within "
    "one epoch\" (from when? ASYNC: a robot may become the candidate while its current cycle, "
    "computed before, is a null move)",
    values=("candidate", "look"), default="candidate",
    meaning={"candidate": "a candidate's epochs are counted from the event at which it becomes "
                          "the candidate (the configuration's)",
             "look": "from its first Look, as the candidate, that moves it"},
    scope=("obs-3.5-epochs",))).name
"""Section 3.5's epoch observations: from when a candidate's epochs count (a reading of the
observation, not of an algorithm: :func:`kverify.search.properties.epoch_check`)."""

