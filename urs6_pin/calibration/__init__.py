"""The robot as built (issue 18): homing on the end stops, and kinematic calibration with the fixed camera
and the platform's marker.

``build_errors``: a design with a workshop's build errors in the fixed gauge (the plant of a simulated robot
as built).
"""
from .build_errors import (
    align_gauge,
    axial_offsets,
    design_with_build_errors,
    gauge_transforms,
    home_of_geometry,
    rigid_fit,
)

__all__ = [
    # build_errors
    "design_with_build_errors", "align_gauge", "gauge_transforms", "rigid_fit", "home_of_geometry", "axial_offsets",
]
