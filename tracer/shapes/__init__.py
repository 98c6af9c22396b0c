"""Primitive shapes, one per module, behind one batched interface (``base.Shape``)."""
from .base import Shape
from .sphere import Sphere
from .box import Box
from .plane import Plane
from .cylinder import Cylinder
from .cone import Cone
from .disc import Disc
from .torus import Torus
from .quadric import Quadric
from .isosurface import Isosurface
from .height_field import HeightField
from .julia import JuliaFractal

__all__ = ["Shape", "Sphere", "Box", "Plane", "Cylinder", "Cone", "Disc", "Torus", "Quadric", "Isosurface", "HeightField", "JuliaFractal"]
