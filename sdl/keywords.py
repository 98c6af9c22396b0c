"""POV-Ray 3.7's reserved words, as data, and the keyword sets of povc's grammar.

A word here that povc's grammar does not use is a feature povc lacks: the
directive evaluator reports it by name instead of as an unknown identifier.
(The list holds the directive words without their '#', and the built-in
constants such as pi and x.)  The keywords that start a statement or a
block value are the grammar's object keywords, read from its ``object``
rule, and a few listed here.
"""
import functools

from .lexer import token_parser

POVRAY_KEYWORDS = frozenset("""
    aa_level aa_threshold abs absorption accuracy acos acosh adaptive adc_bailout agate
    agate_turb albedo all all_intersections alpha altitude always_sample ambient
    ambient_light angle anisotropy aoi aperture append arc_angle area_illumination
    area_light array asc ascii asin asinh assumed_gamma atan atan2 atanh autostop
    average b_spline background bezier_spline bicubic_patch bitwise_and bitwise_or
    bitwise_xor black_hole blob blue blur_samples bmp bokeh bounded_by box boxed bozo
    break brick brick_size brightness brilliance bump_map bump_size bumps camera case
    caustics ceil cells charset checker chr circular clipped_by clock clock_on collect
    color color_map colour colour_map component composite concat cone confidence
    conic_sweep conserve_energy contained_by control0 control1 coords cos cosh count
    crackle crand cube cubic cubic_spline cubic_wave cutaway_textures cylinder
    cylindrical datetime debug declare default defined degrees density density_file
    density_map dents deprecated df3 difference diffuse dimension_size dimensions
    direction disc dispersion dispersion_samples dist_exp distance distance_maximum div
    double_illuminate dtag eccentricity else elseif emission end error error_bound
    evaluate exp expand_thresholds exponent exr exterior extinction face_indices facets
    fade_color fade_colour fade_distance fade_power falloff falloff_angle false fclose
    file_exists filter finish fisheye flatness flip floor focal_point fog fog_alt
    fog_offset fog_type fopen for form frequency fresnel function gamma gather gif
    global global_lights global_settings gradient granite gray gray_threshold green hdr
    height_field hexagon hf_gray_16 hierarchy hollow hypercomplex if ifdef iff ifndef
    image_map image_pattern importance include inside inside_vector int interior
    interior_texture internal interpolate intersection intervals inverse ior irid
    irid_wavelength isosurface jitter jpeg julia julia_fractal lambda lathe leopard
    light_group light_source linear_spline linear_sweep ln load_file local location log
    look_at looks_like low_error_factor macro magnet major_radius mandel map_type marble
    material material_map matrix max max_extent max_gradient max_intersections
    max_iteration max_sample max_trace max_trace_level maximum_reuse media
    media_attenuation media_interaction merge mesh mesh2 mesh_camera metallic method
    metric min min_extent minimum_reuse mm_per_unit mod mortar natural_spline
    nearest_count no no_bump_scale no_image no_radiosity no_reflection no_shadow
    noise_generator normal normal_indices normal_map normal_vectors now number_of_sides
    number_of_tiles number_of_waves object octaves off offset omega omnimax on once
    onion open orient orientation orthographic ovus panoramic parallel parametric
    pass_through pattern pavement perspective pgm phase phong phong_size photons pi
    pigment pigment_map pigment_pattern planar plane png point_at poly poly_wave polygon
    polynomial pot pow ppm precision precompute premultiplied pretrace_end
    pretrace_start prism prod projected_through pwr quadratic_spline quadric quartic
    quaternion quick_color quick_colour quilted radial radians radiosity radius rainbow
    ramp_wave rand range ratio read reciprocal recursion_limit red reflection
    reflection_exponent refraction render repeat rgb rgbf rgbft rgbt right ripples
    rotate roughness samples save_file sblue scale scallop_wave scattering seed select
    sgreen shadowless sin sine_wave sinh sint16be sint16le sint32be sint32le sint8 size
    sky sky_sphere slice slope slope_map smooth smooth_triangle solid sor spacing
    specular sphere sphere_sweep spherical spiral1 spiral2 spline split_union spotlight
    spotted sqr sqrt square sred srgb srgbf srgbft srgbt statistics steps str strcmp
    strength strlen strlwr strupr sturm substr subsurface sum superellipsoid switch sys
    t tan tanh target text texture texture_list texture_map tga thickness threshold tiff
    tightness tile2 tiles tiling tolerance toroidal torus trace transform translate
    translucency transmit triangle triangle_wave triangular true ttf turb_depth
    turbulence type u u_steps uint16be uint16le uint8 ultra_wide_angle undef union up
    use_alpha use_color use_colour use_index utf8 uv_indices uv_mapping uv_vectors v
    v_steps val variance vaxis_rotate vcross vdot version vertex_vectors vlength
    vnormalize vrotate vstr vturbulence warning warp water_level waves while width wood
    wrinkles write x xyz y yes z
""".split())

DIRECTIVES = frozenset("""
    break case debug declare default else elseif end error fclose fopen for if ifdef
    ifndef include local macro range read render statistics switch undef version
    warning while write
""".split())


def is_keyword(word: str) -> bool:
    return word in POVRAY_KEYWORDS


# ------------------------------------------------ keyword sets read from povc's grammar
# The statements and block values that are not objects.  The object keywords
# (sphere, box, ..., union, light_source) are read from the grammar's
# ``object`` rule, so that a new shape needs only its grammar rule and its
# compile method.
_OTHER_STATEMENT_STARTS = frozenset({"CAMERA", "BACKGROUND", "GLOBAL_SETTINGS", "HASH", "DEFAULT",
                                     "SKY_SPHERE", "FOG", "MEDIA", "RAINBOW"})
_OTHER_BLOCK_STARTS = frozenset({"CAMERA", "PIGMENT", "FINISH", "TEXTURE", "TRANSFORM", "BACKGROUND",
                                 "GLOBAL_SETTINGS", "COLOR_MAP", "COLOUR_MAP", "INTERIOR", "SKY_SPHERE", "FOG",
                                 "MATERIAL", "MEDIA", "DENSITY", "RAINBOW"})


def first_terminals(rules, name: str) -> frozenset:
    """The terminals that can start rule ``name``, from Lark's compiled ``rules`` (its FIRST set)."""
    expansions: dict = {}
    for rule in rules:
        expansions.setdefault(rule.origin.name, []).append(rule.expansion)
    nullable: set = set()
    changed = True
    while changed:                      # the rules that can match nothing
        changed = False
        for origin, options in expansions.items():
            if origin not in nullable and any(all(not s.is_term and s.name in nullable for s in option)
                                              for option in options):
                nullable.add(origin)
                changed = True
    out, seen, todo = set(), set(), [name]
    while todo:
        rule = todo.pop()
        if rule in seen:
            continue
        seen.add(rule)
        for option in expansions.get(rule, ()):
            for symbol in option:
                if symbol.is_term:
                    out.add(symbol.name)
                    break
                todo.append(symbol.name)
                if symbol.name not in nullable:
                    break
    return frozenset(out)


@functools.lru_cache(maxsize=None)
def object_keywords() -> frozenset:
    """The keywords that start an object: the first terminals of the ``object`` rule's alternatives."""
    return first_terminals(token_parser().rules, "object")


@functools.lru_cache(maxsize=None)
def statement_starts() -> frozenset:
    """Keywords a top-level statement may start with (a keyword and its balanced braces)."""
    return object_keywords() | _OTHER_STATEMENT_STARTS


@functools.lru_cache(maxsize=None)
def block_starts() -> frozenset:
    """Keywords that start a block value or a statement (a #declare's value ends at its '}')."""
    return object_keywords() | _OTHER_BLOCK_STARTS
