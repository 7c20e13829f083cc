"""Final configurations of Chapter 3, for the algorithms: re-exported from the one goal module.

The definitions (Sections 3.2, 3.2.1, 3.6.2, 3.7.2, 3.8) live in :mod:`kverify.models.goal`, so
the engine, the checker, replay, the classifier and the algorithms judge "final" by the same
code; an algorithm reads them here in its local frame (the functions take plain point
sequences).

Examples
--------
>>> from kverify.geometry import pt
>>> from kverify.numbers import Q
>>> is_final((pt(0, 0),), (pt(1, 0),), 1, Q(1))
True
"""

from __future__ import annotations

from ..models.goal import (CircleStatus, circle_status, circles_disjoint, is_final,
                           is_final_slack, is_final_surplus, is_kepf_final, on_which_circle,
                           slack_parts)

__all__ = ["CircleStatus", "circle_status", "circles_disjoint", "is_final", "is_final_surplus",
           "is_final_slack", "slack_parts", "is_kepf_final", "on_which_circle"]
