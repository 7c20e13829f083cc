"""Exact plane geometry: points, predicates (signs), constructions (new points), isometries.

Layer 1: imports only :mod:`kverify.numbers`.
"""

from __future__ import annotations

from .constructions import (bisector_direction, centroid, circle_circle, line_circle,
                            line_intersection, perpendicular_foot, point_along, project_to_circle,
                            ray_circle, rotate_vector, segment_circle, segment_intersection,
                            tangent_points, unit)
from .point import ORIGIN, Point, Vector, cross, dot, midpoint, norm, norm2, pt
from .predicates import (angle_cmp, angle_sort_key, collinear, compare_angles, compare_dist,
                         half_plane, on_circle, on_segment, orient, point_on_ray, same_direction,
                         segments_intersect, side_of_circle)
from .transforms import Isometry, identity, reflection, rotation, scaling, translation

__all__ = ["Point", "Vector", "ORIGIN", "pt", "dot", "cross", "norm2", "norm", "midpoint",
           "orient", "collinear", "compare_dist", "side_of_circle", "on_circle", "half_plane",
           "angle_cmp", "angle_sort_key", "compare_angles", "on_segment", "segments_intersect",
           "point_on_ray", "same_direction",
           "centroid", "line_circle", "ray_circle", "segment_circle", "circle_circle",
           "tangent_points", "bisector_direction", "perpendicular_foot", "line_intersection",
           "segment_intersection", "point_along", "unit", "rotate_vector", "project_to_circle",
           "Isometry", "identity", "rotation", "reflection", "translation", "scaling"]
