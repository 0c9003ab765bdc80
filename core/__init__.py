"""Pure physics of motion on the rotating Earth, SI units.

Plain floats and NumPy arrays go through the same formulas (a float call
never imports NumPy). Conventions: local frame x south, y east, z up;
ω⃗ = ω(−cos λ, 0, sin λ); azimuth clockwise from north. See physics.md.
"""

from . import constants
from .constants import EARTH_MEAN_RADIUS_M, EARTH_ROTATION_RATE_RAD_S, STANDARD_GRAVITY_M_S2
from . import fall, forces, foucault, frame, launch, plumb, uniform

__all__ = ["constants", "fall", "forces", "foucault", "frame", "launch", "plumb", "uniform",
           "EARTH_MEAN_RADIUS_M", "EARTH_ROTATION_RATE_RAD_S", "STANDARD_GRAVITY_M_S2"]
