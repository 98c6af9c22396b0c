"""The compiled kernels' data layout, declared once.

Everything the Python side and the kernels must agree on lives here (the light
table and its kinds come from the light types' package, ``tracer/lights``): the
kind code of each row of the flat table, the CSG program's operations, the
function machine's opcodes, the fixed buffer sizes, and the fields of every
table handed to the kernels (by name; a table's width is its number of
fields).  ``tracer/flat.py``, ``tracer/paths.py``, ``tracer/functions/program.py``
and the kernels all import these names; ``tests/test_layout.py`` checks that
they agree.

Row kinds: the plain primitives come first, one code each (``cls.kind``, in
the order of the shape registry, ``tracer/shapes``); the kinds with tables of
their own follow, isosurfaces and height fields last (the closest-hit loop tests
``kind >= ISOSURFACE`` to send a row to their searches).
"""
import math
from collections import namedtuple

from ..lights import LIGHT, LIGHT_FIELDS, LIGHT_TYPES   # noqa: F401  (the light table, its types' kinds)
from ..shapes import PRIMITIVES
from ..shapes.base import MAX_CROSSINGS, PARAMETERS   # noqa: F401  (declared with the primitives' rows)
from .fields import fields, table_row   # noqa: F401  (table_row: the rows built from these tables)

INF = math.inf

# -- row kinds ------------------------------------------------------------------------
(CSG,                   # a CSG program over leaf rows
 ROUND_SPHERE,          # a sphere its transform leaves round: crossed in world space
 INSTANCE,              # one placement of a bottom-level table (two-level instancing, below)
 ISOSURFACE,            # a function searched on the stack machine (table ``iso``)
 HEIGHT_FIELD) = range(len(PRIMITIVES), len(PRIMITIVES) + 5)     # a grid of heights (table ``hf``)
PARAMETRIC = HEIGHT_FIELD + 1       # a surface of (u, v) searched on the stack machine (its record in ``par``)
# a primitive's own numbers: its row of ``par`` (isosurfaces and height fields keep their table's row there)

# -- two-level instancing (tracer/flat_instances.py) ----------------------------------------
# A declared object placed many times is one bottom-level table: rows (in the object's own
# space) after the top level's, with a hierarchy of their own whose nodes follow the top
# level's.  Each placement is one INSTANCE row of the top level: ``inv`` carries a ray into the
# object's space (the direction not renormalised, so t is shared), ``par`` holds these fields.
INSTANCE_ROW = namedtuple("InstanceRow", "ROOT SHADING")(0, 1)   # its tree's root node, its first shading row
# What a hit reports for a bottom-level row is a shading row (after every real row): one per
# placement and class of the object's rows (the same texture, texture frame and leaf); a
# bottom-level row's ``casts`` carries its class above the visibility bits.
SHADE_SHIFT = 8

# -- CSG programs (post-order) ------------------------------------------------------------
# A leaf pushes a primitive's crossings, an operator combines the two lists on top, INVERT
# turns the top one inside out, CLIP keeps the crossings of the list below that lie inside
# the top one (clipped_by), BOUND keeps the list below only if the ray meets the solid of the
# top one ahead of its origin (bounded_by).
LEAF, UNION, INTERSECTION, DIFFERENCE, INVERT, CLIP, BOUND = range(7)
# MAX_CROSSINGS (tracer/shapes/base.py): the most crossings per interval list
MAX_DEPTH = 16          # interval lists on the stack
# the entries of the stack the closest-hit loop walks the hierarchy with (kernels/closest.py): a
# hierarchy must be shallower (tracer/flat.py builds it by median splits where the SAH is too deep)
WALK_STACK = 256
HIERARCHY_DEPTH = 120   # the deepest each hierarchy may be (a walk into an instance stacks two)

# -- the function machine (tracer/functions/program.py writes its programs) -----------------
FUNCTION_OPCODES = """LOAD STORE CONST
    ADD SUB MUL DIV POW LT LE EQ NE GT GE AND OR ATAN2 FMOD MIN MAX
    NEG NOT ABS SQRT EXP LOG10 LN SIN COS TAN ASIN ACOS ATAN SINH COSH TANH ASINH ACOSH ATANH
    FLOOR CEIL TRUNC RADIANS DEGREES SQR
    WHERE SELECT3 SELECT4 NOISE RIDGED_MF HETERO_MF""".split()
(LOAD, STORE, CONST, ADD, SUB, MUL, DIV, POW, LT, LE, EQ, NE, GT, GE, AND, OR, ATAN2, FMOD, MIN, MAX,
 NEG, NOT, ABS, SQRT, EXP, LOG10, LN, SIN, COS, TAN, ASIN, ACOS, ATAN, SINH, COSH, TANH, ASINH, ACOSH,
 ATANH, FLOOR, CEIL, TRUNC, RADIANS, DEGREES, SQR, WHERE, SELECT3, SELECT4, NOISE, RIDGED_MF,
 HETERO_MF) = range(len(FUNCTION_OPCODES))
MAX_STACK, MAX_SLOTS = 64, 64       # the machine's stack entries and slots

# an isosurface's working space in ``scratch``: the machine's stack and slots, the halving
# search's stack of pieces, the crossings found
ISO_PIECES = MAX_STACK + MAX_SLOTS
MAX_PIECES = 128
ISO_CROSSINGS = ISO_PIECES + 5 * MAX_PIECES
MAX_ISO_CROSSINGS = 18
SCRATCH = ISO_CROSSINGS + 2 * MAX_ISO_CROSSINGS
CONTAINER = 1           # isosurface crossing parts: 0 the function's surface, 1 + face the container's


# An isosurface's row of ``iso``.
ISO = fields("IsoRow", "SPHERE_CONTAINER", "LO:3", "HI:3", "CENTER:3", "RADIUS", "THRESHOLD", "ACCURACY",
              "MAX_GRADIENT", "MAX_TRACE", "OPEN", "NORMAL_METHOD", "FIRST", "LENGTH")
ISO_FIELDS = ISO.WIDTH
ISO_NORMALS = {"forward": 0, "central": 1}

# A parametric surface's record, in its row's overflow rows of ``par`` (tracer/shapes/parametric.py):
# its container, its (u, v) rectangle, accuracy, max_gradient, where its three functions' programs
# start in ``fn_code`` and their lengths, and its precompute tables: for each of x, y, z the record
# index of its table of lows (then as many highs) per sector, -1 when not precomputed; SECTORS is
# 2 ** depth (0: none).  The tables follow the fields.
PARAMETRIC_RECORD = fields("ParametricRecord", "SPHERE_CONTAINER", "LO:3", "HI:3", "CENTER:3", "RADIUS", "U_MIN",
                            "V_MIN", "U_MAX", "V_MAX", "ACCURACY", "MAX_GRADIENT", "FIRST:3", "LENGTH:3",
                            "PRECOMPUTED:3", "SECTORS")

# A height field's row of ``hf``: samples across (x) and along (z), where in ``hf_data`` its
# heights, the pyramid's minima and maxima, its levels' offsets and widths start, the top
# level, the box's floor and ceiling, smooth, where its smooth normals start, the grid scale,
# the shape's own transform's inverse and linear part (3 x 3 each, row by row).
HF = fields("HeightFieldRow", "NX", "NZ", "HEIGHTS", "LO_ALL", "HI_ALL", "OFFSETS", "WIDTHS", "TOP", "YMIN", "YMAX",
             "SMOOTH", "NORMALS", "SCALE:3", "INVERSE:9", "LINEAR:9")
HF_FIELDS = HF.WIDTH

# -- lights, pigments, normal patterns, fog (tracer/paths.py fills their tables) -----------
# A light's row of ``light_spec`` (``LIGHT``, ``LIGHT_FIELDS``) and its kind codes (each type's
# ``kind``, in the order of the light registry ``LIGHT_TYPES``) are declared by the light types'
# package, ``tracer/lights``, and imported above.
SOLID, CHECKER = 1, 2           # pigments the kernel colours itself (0: a pattern left to numpy)
BUMPS, DENTS, WRINKLES = 1, 2, 3
GROUND_FOG = 2
BOUND_HUGE = 2.0e10             # the depth of rays that escape
# ``trace_paths``'s ``settings`` and ``camera_rays``'s ``camera``.
SETTINGS = fields("Settings", "MIN_HIT", "SHADOW_TOLERANCE", "MAX_DISTANCE", "ADC_BAILOUT", "MAX_TRACE_LEVEL",
                   "SKY", "ANY_TRANSPARENCY", "NOISE_GENERATOR", "IRID_WAVELENGTH:3", "LEGACY_OPACITY")
# A texture's row of ``finish``: what the finish adds to the plain terms (tracer/scene.py's Finish):
# the colour reflected at normal incidence, the falloff, Fresnel (1) or not, POV-Ray's reflection
# exponent (1 / the exponent written), metallic reflection, conserve_energy, crand, and iridescence.
FINISH = fields("FinishRow", "REFLECTION_MIN:3", "FALLOFF", "FRESNEL", "EXPONENT", "METALLIC_REFLECTION",
                 "CONSERVE_ENERGY", "CRAND", "IRID", "IRID_THICKNESS", "IRID_TURBULENCE")
# A camera: its type (below), its vectors after POV-Ray's rules (tracer/camera.py), its ``angle``
# (degrees) and a spherical camera's two angles.
CAMERA = fields("CameraRow", "KIND", "LOCATION:3", "DIRECTION:3", "RIGHT:3", "UP:3", "ANGLE", "H_ANGLE", "V_ANGLE")
(PERSPECTIVE, ORTHOGRAPHIC, FISHEYE, ULTRA_WIDE_ANGLE, OMNIMAX, PANORAMIC, CYLINDER_1, CYLINDER_2, CYLINDER_3,
 CYLINDER_4, SPHERICAL) = range(11)
# A fog's row of ``fogs``.
FOG = fields("FogRow", "DISTANCE", "COLOR:5", "TYPE", "OFFSET", "ALT", "UP:3", "TURBULENT", "TURBULENCE:3",
              "TURB_DEPTH", "OCTAVES", "OMEGA", "LAMBDA")
FOG_FIELDS = FOG.WIDTH


# -- which rays see a row: its bits of ``casts``, and the closest-hit loop's modes -----------
# An image ray is a camera ray, or one refracted from it with no reflection on the way; a
# reflected ray has been mirrored somewhere on the way (POV-Ray's no_image, no_reflection).
CASTS_SHADOW, NO_IMAGE, NO_REFLECTION = 1, 2, 4
(NEAREST,               # every row, the nearest hit and its normal
 ANY_CASTER,            # shadow casters only, the first blocker found
 NEAREST_CASTER,        # shadow casters only, the nearest (transparent blockers), no normal
 NEAREST_IMAGE,         # NEAREST for image rays: rows without NO_IMAGE
 NEAREST_REFLECTED) = range(5)   # NEAREST for reflected rays: rows without NO_REFLECTION


# -- the flat table and its hierarchy, as the kernels take them ------------------------------
# ``closest`` and ``trace_paths`` take these arrays first (after the rays), in this order, with
# these types (numba's spelling; build.py compiles them so): tracer/flat.py hands them over
# as one ``Geometry``.
GEOMETRY = {
    "kind": "i8[::1]", "inv": "f8[:,:,::1]", "par": "f8[:,::1]", "casts": "i8[::1]", "unbounded": "i8[::1]",   # casts: visibility bits
    # the bounding hierarchy
    "node_lo": "f8[:,::1]", "node_hi": "f8[:,::1]", "node_left": "i8[::1]", "node_right": "i8[::1]",
    "node_first": "i8[::1]", "node_count": "i8[::1]", "node_axis": "i8[::1]", "order": "i8[::1]",
    # CSG programs
    "prog_first": "i8[::1]", "prog_count": "i8[::1]", "prog_op": "i8[::1]", "prog_arg": "i8[::1]",
    "prog_tol": "f8[::1]",
    # isosurfaces: their table, the function programs, the noise tables, the steepest slopes met
    "iso": "f8[:,::1]", "fn_code": "i8[:,::1]", "fn_constants": "f8[::1]", "noise_values": "f8[::1]",
    "noise_hash": "i8[::1]", "iso_gradient": "f8[::1]",
    # height fields: their table and their arrays end to end
    "hf": "f8[:,::1]", "hf_data": "f8[::1]",
}
Geometry = namedtuple("Geometry", list(GEOMETRY))

# ``trace_paths`` then takes the scene's textures, lights, fog and normal patterns (tracer/paths.py's
# ``PathTables``) and the arrays it fills, in these orders.
I, V, F, F3 = "i8[::1]", "f8[::1]", "f8[:,::1]", "f8[:,:,::1]"
SCENE_TABLES = {
    "row_texture": I, "row_frame": F3, "row_framed": I,                    # each row's texture and its frame
    "constant": I, "constant_color": F, "checker_color": F3,               # the pigments the kernel colours
    "pigment_frame": "f8[:,:,:,::1]", "pigment_framed": I,
    "base": F, "diffuse": V, "brilliance": V, "phong": V, "phong_size": V,  # the finishes
    "specular": V, "roughness": V, "metallic": V, "reflection": F, "finish": F,
    "texture_interior": I, "interiors": F,                                 # interiors: ior, fading
    "light_position": F, "light_color": F, "light_casts": I, "light_spec": F,   # lights (``LIGHT`` rows)
    "settings": V, "background": V,                                       # ``SETTINGS``
    "fogs": F, "solid_texture": I, "solid": I,                             # fog (``FOG`` rows)
    "normal_kind": I, "normal_amount": V, "normal_generator": I,           # normal patterns
    "normal_point": F3, "normal_linear": F3, "normal_inverse": F3,
}
SceneTables = namedtuple("SceneTables", list(SCENE_TABLES))
PATH_OUTPUTS = {
    "color": F, "found": I, "transmit": V,                                 # per ray
    "rec_ray": I, "rec_texture": I, "rec_point": F, "rec_factor": F,       # records numpy finishes
    "counts": I,                                                           # records written, rays traced
}
PathOutputs = namedtuple("PathOutputs", list(PATH_OUTPUTS))
