"""Exhaustive enumeration of small instances (issue 5): lattices, orderly generation, counts."""
