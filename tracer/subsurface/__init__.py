"""POV-Ray 3.7's subsurface light transport (``finish { subsurface { translucency C } }`` with
``global_settings { subsurface { } }``): the settings, the dipole's math, the numbers it draws and
the light each hit gathers from beneath the surface (``transport.py``)."""
from .settings import SubsurfaceSettings

__all__ = ["SubsurfaceSettings"]
