"""Pictures of configurations, witnesses and traces (matplotlib, imported lazily).

Floats appear here and only here: coordinates are approximated for drawing, never for deciding.
"""

from __future__ import annotations

from .config import Overlay, draw_configuration, save_figure

__all__ = ["Overlay", "draw_configuration", "save_figure"]
