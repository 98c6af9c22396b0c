"""The tracer's scene model: what a scene is, independent of any file format.

Everything here can be built from Python directly::

    from tracer import Scene, Camera, PointLight, Texture, Finish, Solid
    from tracer.shapes import Sphere
    scene = Scene(camera=Camera.look_at(location=(0, 1, -3), look_at=(0, 0, 0)))
    scene.add(Sphere((0, 0, 0), 1, texture=Texture(Solid((1, 0, 0)))))
    scene.lights.append(PointLight((5, 5, -5), (1, 1, 1)))
"""
from __future__ import annotations

import copy
import dataclasses
from dataclasses import dataclass, field

import numpy as np

from .transform import IDENTITY, Transform
from .lights import BY_NAME, LIGHT_TYPES, fading
from .camera import Camera
from .patterns import Pigment, Solid
from .normals import Normal


def rgb(c) -> np.ndarray:
    """A colour as three floats (a scalar means grey)."""
    return np.broadcast_to(np.asarray(c, dtype=np.float64), (3,)).copy()


@dataclass
class Finish:
    """The classic finish: ambient, diffuse, highlights, reflection (POV-Ray's defaults).

    Reflection is POV-Ray's ``reflection { min, max falloff fresnel exponent metallic }``:
    ``reflection`` is the colour reflected facing the ray (the max), ``reflection_min`` the one
    at normal incidence (None: the same), blended by ``(1 - cos) ** reflection_falloff`` or,
    with ``fresnel``, by the Fresnel reflectance of the interior's index.  ``conserve_energy``
    lets through only what is not reflected; ``crand`` darkens the diffuse light by a random
    amount up to it; ``irid`` tints the light by thin-film interference (``irid_thickness``,
    ``irid_turbulence``).
    """
    ambient: np.ndarray = field(default_factory=lambda: rgb(0.1))
    emission: np.ndarray = field(default_factory=lambda: rgb(0.0))
    diffuse: float = 0.6
    diffuse_back: float = 0.0      # POV-Ray's backside illumination: the diffuse of light from behind the surface
    brilliance: float = 1.0
    phong: float = 0.0
    phong_size: float = 40.0
    specular: float = 0.0
    roughness: float = 0.05
    metallic: float = 0.0
    reflection: np.ndarray = field(default_factory=lambda: rgb(0.0))
    reflection_min: np.ndarray | None = None
    reflection_falloff: float = 1.0
    fresnel: bool = False
    reflection_exponent: float = 1.0
    reflection_metallic: float = 0.0
    conserve_energy: bool = False
    crand: float = 0.0
    irid: float = 0.0
    irid_thickness: float = 0.0
    irid_turbulence: float = 0.0
    # the old interior keywords a finish may hold, which POV-Ray moves to the object's interior
    # (sdl/legacy_finish.py): None where not given; how much light passes through the surface
    legacy_ior: float | None = None
    legacy_caustics: float | None = None
    legacy_refraction: float = 1.0
    # subsurface { translucency C anisotropy C } (tracer/subsurface): the mean free path per colour
    # channel in millimetres (None: the finish has no subsurface block); anisotropy is read, and
    # unused, as in POV-Ray 3.7
    subsurface_translucency: np.ndarray | None = None
    subsurface_anisotropy: np.ndarray = field(default_factory=lambda: rgb(0.0))
    # the diffuse value as written, before ``diffuse albedo`` rescaled it (None: ``diffuse`` itself)
    raw_diffuse: float | None = None

    def copy(self) -> "Finish":
        return copy.deepcopy(self)

    @property
    def reflection_low(self) -> np.ndarray:
        """The colour reflected at normal incidence (``reflection_min``, else the max)."""
        return self.reflection if self.reflection_min is None else rgb(self.reflection_min)

    @property
    def reflects(self) -> bool:
        return bool(np.any(self.reflection > 0) or np.any(self.reflection_low > 0))


@dataclass(eq=False)
class Interior:
    """What is inside a surface: its index of refraction, how light fades through it, and its
    media (``tracer/media.py``), which rays see only in hollow objects, as in POV-Ray."""
    ior: float = 1.0
    fade_distance: float = 0.0
    fade_power: float = 0.0
    fade_color: np.ndarray = field(default_factory=lambda: rgb(0.0))
    # POV-Ray's faked caustics: shadows through the surface brightened where it faces the light,
    # by 1 + |cos| ** caustics (45 times the value written)
    caustics: float = 0.0
    media: tuple = ()
    hollow: bool = False
    # POV-Ray's dispersion: the ratio of the index for violet to that for red, and how many bands
    # of the spectrum a refracted ray is split into (``tracer/dispersion.py``)
    dispersion: float = 1.0
    dispersion_samples: int = 7
    # False where a scene wrote no ior: POV-Ray then gives the interior the air's index and
    # drops its dispersion
    ior_given: bool = True
    # the share of the light through the surface that goes on (POV-Ray's old refraction amount,
    # from a finish: sdl/legacy_finish.py)
    refraction: float = 1.0

    @property
    def has_media(self) -> bool:
        return bool(self.media) and self.hollow

    @property
    def refracts(self) -> bool:
        return abs(self.ior - 1.0) >= 1e-10

    @property
    def dispersion_ratio(self) -> float:
        """The dispersion refraction uses: 1 (none) where no ior was given, as in POV-Ray."""
        return self.dispersion if self.ior_given else 1.0


@dataclass
class Texture:
    """A pigment, a finish and perhaps a normal, with the transform from texture space to the
    owner's parent space.

    ``interior`` belongs to the object, not the texture, in POV-Ray; it
    travels with the texture here so that every hit knows it.
    """
    pigment: Pigment = field(default_factory=lambda: Solid((0, 0, 0)))
    finish: Finish = field(default_factory=Finish)
    transform: Transform = IDENTITY
    interior: Interior | None = None
    # a normal pattern (tracer.normals.Normal) tilting the shading normal, or None
    normal: Normal | None = None
    # made from the default only to carry an object's interior: POV-Ray's object has no texture
    interior_only: bool = False

    def copy(self) -> "Texture":
        return Texture(self.pigment.copy(), self.finish.copy(), self.transform, self.interior,
                       None if self.normal is None else self.normal.copy(), self.interior_only)

    def transformed(self, t: Transform) -> "Texture":
        out = self.copy()
        out.transform = self.transform.then(t)
        return out

    def plain(self) -> list:
        """The plain textures it is made of: itself (``tracer/textures.py`` has the others)."""
        return [self]


# Each light type's radius and falloff when not given (``tracer/lights``: a spotlight's are angles in
# degrees, a cylinder light's distances from its axis).
LIGHT_DEFAULTS = {cls.name: cls.defaults for cls in LIGHT_TYPES}


@dataclass
class PointLight:
    """A light source: a point, a spotlight or a cylinder light (POV-Ray's kinds).

    ``kind`` "spot" lights a cone from ``location`` towards ``point_at``: full
    within ``radius`` degrees of the axis, fading smoothly to nothing at
    ``falloff`` degrees, and by cos(angle)^``tightness`` throughout.  A
    "cylinder" light shines along the axis (from ``location`` towards
    ``point_at``) in parallel rays, within ``radius`` (full) and ``falloff``
    (nothing) of it.  ``parallel`` lights send parallel rays along
    ``point_at - location``.  ``fade_distance`` and ``fade_power`` (when
    both are set) scale light at distance d by 2 / (1 + (d / fade_distance)^fade_power).
    """
    location: np.ndarray
    color: np.ndarray = field(default_factory=lambda: rgb(1.0))
    shadowless: bool = False
    kind: str = "point"
    point_at: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 1.0]))
    radius: float | None = None
    falloff: float | None = None
    tightness: float = 0.0
    parallel: bool = False
    fade_distance: float = 0.0
    fade_power: float = 0.0
    area: "AreaLight | None" = None
    area_illumination: bool = False     # full area lighting (tracer/area_illumination.py)
    # whether media scatter this light (media_interaction), and whether the atmosphere's media and
    # the fog dim it on the way (media_attenuation; interiors' media always do)
    media_interaction: bool = True
    media_attenuation: bool = False
    photons: object = None          # its photons { } flags (tracer/photons/settings.py), or None
    # POV-Ray's projected_through: an object (a tracer Node, not in the scene) the light passes
    # through only (``lighting.through_projector``), or None
    projected_through: object = None

    def __post_init__(self):
        if self.kind not in LIGHT_DEFAULTS:
            raise ValueError(f"unknown light kind {self.kind!r}")
        self.location = np.asarray(self.location, dtype=np.float64)
        self.point_at = np.asarray(self.point_at, dtype=np.float64)
        self.color = rgb(self.color)
        radius, falloff = LIGHT_DEFAULTS[self.kind]
        self.radius = radius if self.radius is None else float(self.radius)
        self.falloff = falloff if self.falloff is None else float(self.falloff)

    @property
    def direction(self) -> np.ndarray:
        """From the light towards point_at, of unit length (unless the two coincide)."""
        v = self.point_at - self.location
        length = float(np.sqrt(v @ v))
        return v / length if length > 1e-10 else v

    @property
    def plain(self) -> bool:
        """A point light whose light is the same everywhere (nothing to attenuate)."""
        return (not BY_NAME[self.kind].attenuates and not self.parallel and self.area is None
                and self.projected_through is None and not fading.fades(self))

    def transformed(self, t: Transform) -> "PointLight":
        area = self.area and dataclasses.replace(self.area, axis1=t.vector(self.area.axis1),
                                                 axis2=t.vector(self.area.axis2))
        projector = self.projected_through and self.projected_through.clone().transformed(t)
        return dataclasses.replace(self, location=t.point(self.location), point_at=t.point(self.point_at),
                                   area=area, projected_through=projector)


@dataclass
class AreaLight:
    """``area_light <axis1>, <axis2>, size1, size2``: a grid of size1 x size2 lights spanning the two
    axes around the light's location, whose shadows are averaged (the light itself, its
    direction and attenuation, are the centre's, as in POV-Ray).

    The grid is sampled as POV-Ray samples it: its four corners, then each quarter again
    while the quarter is wider than 2 x 2 and either its level is below ``adaptive`` (100
    unless given: every point of the grid) or two neighbouring corners differ by more than
    0.1 (the sum of the channels' differences).  ``jitter`` moves each sample randomly
    within its cell, ``circular`` rounds the grid into a disc, ``orient`` turns it to face
    each lit point (a disc of the first axis's radius).
    """
    axis1: np.ndarray
    axis2: np.ndarray
    size1: int
    size2: int
    adaptive: int = 100
    jitter: bool = False
    circular: bool = False
    orient: bool = False

    def __post_init__(self):
        self.axis1 = np.asarray(self.axis1, dtype=np.float64)
        self.axis2 = np.asarray(self.axis2, dtype=np.float64)


@dataclass
class Settings:
    """global_settings that change the image."""
    assumed_gamma: float = 1.0
    # False: POV-Ray's legacy mode (no #version 3.7, no assumed_gamma): values go to the file as they are
    gamma_correction: bool = True
    # the scene's #version: a few POV-Ray rules (the sky sphere's layering) changed in 3.7
    language_version: float = 3.7
    max_trace_level: int = 5
    adc_bailout: float = 1.0 / 255.0
    ambient_light: np.ndarray = field(default_factory=lambda: rgb(1.0))
    noise_generator: int = 2
    irid_wavelength: np.ndarray = field(default_factory=lambda: np.array([0.70, 0.52, 0.48]))
    number_of_waves: int = 10       # the wave sources of ripples and waves (tracer/patterns/ripples.py)
    radiosity: object = None        # a ``tracer.radiosity.RadiositySettings``, or None: no radiosity
    photons: object = None          # global_settings { photons { } } (tracer/photons/settings.py), or None
    # subsurface light transport (tracer/subsurface): its settings, or None; scene units in millimetres
    subsurface: object = None
    mm_per_unit: float = 10.0
    quality: int = 9                # the +Q level (tracer/quality.py): what the shading leaves out below 9
    output_alpha: bool = False      # +UA: the image keeps an alpha channel (tracer/alpha.py)


@dataclass
class SkySphere:
    """Pigments painted on an infinitely distant sphere, seen by rays that escape.

    Pigments are evaluated at the ray's direction (a point on the unit
    sphere) moved by the inverse of ``transform``; later pigments lie under
    earlier ones, showing through their filter and transmit.
    """
    pigments: list = field(default_factory=list)
    transform: Transform = IDENTITY
    emission: np.ndarray = field(default_factory=lambda: rgb(1.0))


@dataclass
class Scene:
    camera: Camera = field(default_factory=Camera)
    lights: list = field(default_factory=list)
    objects: list = field(default_factory=list)
    # rgbft; POV-Ray's default background is black and fully transmitting
    background: np.ndarray = field(default_factory=lambda: np.array([0.0, 0, 0, 0, 1]))
    settings: Settings = field(default_factory=Settings)
    default_texture: Texture = field(default_factory=Texture)
    sky_sphere: SkySphere | None = None
    # fog { ... } statements (tracer.fog.Fog), all applied to every ray
    fogs: list = field(default_factory=list)
    # rainbow { } statements (tracer/rainbow.py)
    rainbows: list = field(default_factory=list)
    # media { } outside any object (tracer/media.py): seen by rays outside solid objects
    atmosphere: list = field(default_factory=list)

    def add(self, node):
        self.objects.append(node)
        return node
