"""Radiosity as POV-Ray 3.7 computes it: diffuse light between surfaces, from an irradiance cache.

``settings.py`` holds global_settings' radiosity block and the per-bounce values POV-Ray derives from
it, ``directions.py`` the hemisphere sample directions, ``cache.py`` the samples and their reuse,
``gather.py`` the ambient term of a batch of hits (reuse, else gather), ``pretrace.py`` the passes
that fill the cache before the image is traced.
"""
from .settings import RadiositySettings

__all__ = ["RadiositySettings"]
