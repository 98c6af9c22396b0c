"""povc's ray tracer: a scene model and a batched (wavefront) renderer in numpy.

It knows nothing of POV-Ray's language; ``sdl`` compiles scenes into it.
"""
from .transform import Transform, IDENTITY
from .camera import Camera
from .patterns import Pigment, Solid, Checker, PatternPigment, ColorMap
from .scene import AreaLight, Scene, Texture, Finish, PointLight, Settings, Interior, SkySphere
from .node import Node
from .scheduler import render_image

__all__ = ["Transform", "IDENTITY", "Camera", "Pigment", "Solid", "Checker", "PatternPigment",
           "ColorMap", "Scene", "Texture", "Finish", "PointLight", "AreaLight", "Settings", "Interior",
           "SkySphere", "Node", "render"]


def render(*args, **kwargs):
    """Render a scene to a linear float image (H, W, 3); see ``tracer.scheduler``."""
    return render_image(*args, **kwargs)
