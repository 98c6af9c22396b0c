"""POV-Ray's value semantics: floats, vectors, colours, and their arithmetic.

POV-Ray evaluates every numeric expression as 1 to 5 components.  When two
operands differ in size the smaller one is promoted: a float fills every
component, a shorter vector is padded with zeros.  Colours are five
channels (red, green, blue, filter, transmit).  Truth is ``|x| > 1e-10``.

Values are plain Python floats, ``Vector`` (a tuple of 2-5 floats),
``Color`` (a tuple of 5 floats) and ``str``.  Errors are ``ValueError``
with a message; the compiler adds the location.
"""
from __future__ import annotations

import math
import re
import time

import numpy as np

from tracer import Node, Transform, noise

from .checks import FLOAT32_MAX

EPSILON = 1e-10


class _NonFiniteCount:
    """How many non-finite values (inf, NaN) the value types have made, and extreme ones (a
    magnitude from EXTREME up, or a non-zero one below 1/EXTREME: Python's own float arithmetic in
    a model constructor can make inf from those without a word, ``r * r`` or ``1 / r``): a parse's
    model is scanned for them (sdl.finite_model) only once this has moved since the parse began."""
    made = 0


NON_FINITE = _NonFiniteCount()

# the magnitude from which a finite value counts as extreme (its square overflows long before
# 1e308 is reached by a product of two: 1e100 leaves room for a constructor's products of three)
EXTREME = 1e100
_TINY = 1.0 / EXTREME


def note_float(value: float) -> float:
    """A float, counted in NON_FINITE when it is inf, NaN or extreme (see _NonFiniteCount)."""
    a = abs(value)
    if not a < EXTREME or (a < _TINY and a != 0.0):
        NON_FINITE.made += 1
    return value


def _note(value: tuple) -> tuple:
    """A vector or colour, counted in NON_FINITE when a component is inf, NaN or extreme."""
    if not all(map(math.isfinite, value)) or not max(map(abs, value)) < EXTREME:
        NON_FINITE.made += 1
    return value


class Vector(tuple):
    """A vector of 2 to 5 floats."""

    def __new__(cls, items):
        return _note(super().__new__(cls, map(float, items)))

    def __repr__(self):
        return f"<{', '.join(f'{v:g}' for v in self)}>"


class Color(tuple):
    """A colour: red, green, blue, filter, transmit."""

    def __new__(cls, items=(0, 0, 0, 0, 0)):
        items = [float(v) for v in items]
        items += [0.0] * (5 - len(items))
        color = _note(super().__new__(cls, items[:5]))
        if any(abs(v) > FLOAT32_MAX and math.isfinite(v) for v in color):
            raise ValueError(f"a colour component must be at most {FLOAT32_MAX:.3g} (POV-Ray keeps "
                             f"colours as 32-bit floats), got {color!r}")
        return color

    @property
    def rgb(self):
        return tuple(self[:3])

    def __repr__(self):
        return f"rgbft <{', '.join(f'{v:g}' for v in self)}>"


def stored(v):
    """``v`` as an identifier holds it: POV-Ray keeps a colour (any five-number value) in single
    precision, so ``#declare C = rgb 0.1`` holds 0.100000001490116."""
    if isinstance(v, (Color, Vector)) and len(v) == 5:
        return type(v)(float(c) for c in np.asarray(v, np.float32))
    return v


def is_number(v) -> bool:
    return isinstance(v, float) and not isinstance(v, bool)


def is_numeric(v) -> bool:
    return isinstance(v, (float, Vector, Color))


def type_name(v) -> str:
    if isinstance(v, float):
        return "a float"
    if isinstance(v, Color):
        return "a colour"
    if isinstance(v, Vector):
        return "a vector"
    if isinstance(v, str):
        return "a string"
    kind = getattr(v, "kind", None) or _TRACER_KINDS.get(type(v).__name__)
    if kind is None:
        kind = "object" if isinstance(v, Node) else type(v).__name__.lower()
    return f"an {kind}" if kind[0] in "aeiou" else f"a {kind}"


# Names of the tracer's model types, as POV-Ray calls them.
_TRACER_KINDS = {"Function": "function", "Transform": "transform", "Texture": "texture", "Finish": "finish",
                 "Layered": "texture", "TextureMap": "texture", "Average": "texture",
                 "PointLight": "light_source", "Solid": "pigment", "Checker": "pigment"}


def components(v) -> tuple:
    return (v,) if isinstance(v, float) else tuple(v)


def promote(v, n: int) -> tuple:
    """``v`` as ``n`` components: a float fills them all, a vector is padded with zeros."""
    if isinstance(v, float):
        return (v,) * n
    c = tuple(v)
    return c + (0.0,) * (n - len(c)) if len(c) < n else c


def _require_numeric(v, what="a numeric expression"):
    if not is_numeric(v):
        raise ValueError(f"expected {what} but found {type_name(v)}")


def _combine(a, b, f):
    """Apply ``f`` component-wise with POV-Ray's promotion; keeps the richer type."""
    ta, tb = type(a), type(b)
    if ta is float:                  # the common cases first, with the same results as below
        if tb is float:
            return finite_result(float(f(a, b)))
        if tb is Vector:
            return Vector([f(a, y) for y in b])
    elif ta is Vector:
        if tb is float:
            return Vector([f(x, b) for x in a])
        if tb is Vector and len(a) == len(b):
            return Vector(map(f, a, b))
    _require_numeric(a)
    _require_numeric(b)
    if isinstance(a, float) and isinstance(b, float):
        return finite_result(float(f(a, b)))
    n = max(len(components(a)), len(components(b)))
    if isinstance(a, Color) or isinstance(b, Color):
        n = 5
    values = [f(x, y) for x, y in zip(promote(a, n), promote(b, n))]
    if isinstance(a, Color) or isinstance(b, Color):
        return Color(values)
    return Vector(values)


def _map(a, f):
    _require_numeric(a)
    if isinstance(a, float):
        return float(f(a))
    return type(a)(f(x) for x in a)


def truth(v) -> bool:
    if not isinstance(v, float):
        raise ValueError(f"expected a float condition but found {type_name(v)}")
    return abs(v) > EPSILON


def _div(x, y):
    """POV-Ray's division: by exactly 0 it is +inf whatever x is (the caller warns)."""
    if y == 0.0:
        return math.inf
    return x / y


BINARY = {
    "add": lambda x, y: x + y,
    "sub": lambda x, y: x - y,
    "mul": lambda x, y: x * y,
    "div": _div,
    "lt": lambda x, y: float(x < y),
    "le": lambda x, y: float(x <= y or not abs(x - y) > EPSILON),   # NaN's difference: equal, as POV-Ray
    "eq": lambda x, y: float(not abs(x - y) > EPSILON),
    "ne": lambda x, y: float(abs(x - y) > EPSILON),
    "ge": lambda x, y: float(x >= y or not abs(x - y) > EPSILON),
    "gt": lambda x, y: float(x > y),
    "and_op": lambda x, y: float(abs(x) > EPSILON and abs(y) > EPSILON),
    "or_op": lambda x, y: float(abs(x) > EPSILON or abs(y) > EPSILON),
}


# two strings compared by their characters' codes, as POV-Ray compares them (1.0 true, 0.0 false)
STRING_COMPARISONS = {
    "str_lt": lambda a, b: a < b, "str_le": lambda a, b: a <= b, "str_eq": lambda a, b: a == b,
    "str_ne": lambda a, b: a != b, "str_ge": lambda a, b: a >= b, "str_gt": lambda a, b: a > b,
}


def compare_strings(op: str, a, b) -> float:
    if not (isinstance(a, str) and isinstance(b, str)):
        raise ValueError(f"expected two strings to compare but found {type_name(a)} and {type_name(b)}")
    return float(STRING_COMPARISONS[op](a, b))


def binary(op: str, a, b):
    return _combine(a, b, BINARY[op])


def negate(a):
    return _map(a, lambda x: -x)


def logical_not(a):
    return _map(a, lambda x: 0.0 if abs(x) > EPSILON else 1.0)


# --------------------------------------------------------------- conversions
def to_float(v, what="a float") -> float:
    if isinstance(v, float):
        return v
    raise ValueError(f"expected {what} but found {type_name(v)}")


def to_vector(v, n: int = 3, what="a vector") -> tuple:
    """A float or vector as ``n`` floats (a float fills them all, as POV-Ray promotes)."""
    if isinstance(v, float):
        return (v,) * n
    if isinstance(v, Vector) and not isinstance(v, Color):
        return promote(v, n)[:n]
    raise ValueError(f"expected {what} but found {type_name(v)}")


def to_color(v) -> Color:
    """A colour from a colour, vector (padded with zeros) or float (fills all five channels)."""
    if isinstance(v, Color):
        return v
    if isinstance(v, float):
        return Color((v,) * 5)
    if isinstance(v, Vector):
        return Color(v)
    raise ValueError(f"expected a colour but found {type_name(v)}")


def srgb_to_working(c: float, assumed_gamma: float = 1.0) -> float:
    """An ``srgb`` channel as POV-Ray decodes it into the working gamma's values, in single
    precision as it computes it: the sRGB curve's light, then encoded by 1 / assumed_gamma
    (negative light clipped to 0 there)."""
    f = np.float32
    x = f(c)
    light = x / f(12.92) if x < f(0.04045) else np.power((x + f(0.055)) / f(1.055), f(2.4))
    if assumed_gamma == 1.0:
        return float(light)
    return float(np.power(max(light, f(0.0)), f(1.0) / f(assumed_gamma)))


_CHANNEL = {"red": 0, "green": 1, "blue": 2, "filter": 3, "transmit": 4}
_AXIS = {"x": 0, "y": 1, "z": 2, "t": 3, "u": 0, "v": 1}


def dot(v, name: str) -> float:
    """``v.x``, ``c.red``, ``c.gray`` ..."""
    if not isinstance(v, (Vector, Color)):
        raise ValueError(f"'.{name}' needs a vector or colour but found {type_name(v)}")
    if name in ("gray", "grey"):
        c = promote(v, 3)
        return finite_result(0.297 * c[0] + 0.589 * c[1] + 0.114 * c[2])     # may overflow
    index = _CHANNEL.get(name, _AXIS.get(name))
    if index >= len(v):
        raise ValueError(f"'.{name}' is out of range for a {len(v)}-component vector")
    return float(v[index])


# ----------------------------------------------------------------- built-ins
def _f(args, n, name):
    if len(args) != n:
        raise ValueError(f"{name}() takes {n} argument{'s' if n != 1 else ''}, got {len(args)}")
    return [to_float(a, f"a float argument to {name}()") for a in args]


def _v3(a, name):
    return to_vector(a, 3, f"a vector argument to {name}()")


# C's NaN from an invalid operation (x86's default NaN has its sign bit set: printf's "-nan")
C_INVALID = -math.nan


def _math1(fn):
    """A C math function of one float: an overflow is inf, a domain error C's invalid NaN."""
    def call(args, name):
        (x,) = _f(args, 1, name)
        try:
            return float(fn(x))
        except DomainError:
            raise
        except OverflowError:
            return math.copysign(math.inf, x) if name == "sinh" else math.inf
        except ValueError:
            return C_INVALID
    return call


class ClampedArgument(ValueError):
    """An argument POV-Ray moves into the function's domain, going on with a warning: the
    caller prints ``warning`` where the call stands and takes ``result``."""

    def __init__(self, result, warning: str):
        super().__init__(warning)
        self.result, self.warning = result, warning


def _unit_domain(fn):
    """acos/asin: an argument beyond [-1, 1] is clamped to it, with POV-Ray's warning."""
    def call(args, name):
        (x,) = _f(args, 1, name)
        if -1.0 <= x <= 1.0:
            return fn(x)
        raise ClampedArgument(fn(max(-1.0, min(1.0, x))), f"Domain error in {name}.")
    return call


# C's conversion of a double to a 32-bit int as POV-Ray's (int) casts do on x86: toward zero,
# and the "integer indefinite" value for anything out of range
INT_MIN, INT_MAX = -2 ** 31, 2 ** 31 - 1


def c_int(x: float) -> int:
    """``(int)x`` as POV-Ray computes int(), div() and the bitwise functions' operands."""
    if not math.isfinite(x) or not INT_MIN <= math.trunc(x) <= INT_MAX:
        return INT_MIN
    return math.trunc(x)


class DomainError(ValueError):
    """A call POV-Ray itself refuses, with its message."""


def _int_quotient(a, b):
    """div(): (int)(a / b); a division by 0 gives C's inf or NaN, so the indefinite integer."""
    return float(c_int(a / b)) if b else float(INT_MIN)


def _pow(x, y):
    """POV-Ray refuses 0 to the power 0; 0 to a negative power is C's inf."""
    if x == 0.0 and y == 0.0:
        raise DomainError("Domain error.")
    if x == 0.0 and y < 0.0:
        return math.inf
    try:
        return math.pow(x, y)
    except OverflowError:       # C's: -inf for a negative base to an odd whole power
        return -math.inf if x < 0 and y.is_integer() and y % 2 == 1 else math.inf


def _atanh(x):
    """C's atanh: +-inf at +-1 (NaN beyond, from _math1)."""
    return math.copysign(math.inf, x) if abs(x) == 1.0 else math.atanh(x)


def _atan2(y, x):
    """POV-Ray refuses atan2 where both arguments are false (|v| <= 1e-10)."""
    if not (abs(y) > EPSILON or abs(x) > EPSILON):
        raise DomainError("Domain error in atan2!")
    return math.atan2(y, x)


def _math2(fn):
    def call(args, name):
        x, y = _f(args, 2, name)
        try:
            return float(fn(x, y))
        except DomainError:
            raise
        except OverflowError:
            return math.inf
        except (ValueError, ZeroDivisionError):
            return C_INVALID
    return call


def _log(base):
    """ln/log: POV-Ray refuses an argument <= 0 with its message."""
    def fn(x):
        if x <= 0:
            raise DomainError(f"{'ln' if base is None else 'log'} of negative number {x:f}")
        return math.log(x) if base is None else math.log10(x)
    return fn


def _sqrt(x):
    """sqrt: POV-Ray refuses a negative argument with its message."""
    if x < 0:
        raise DomainError(f"sqrt of negative number {x:f}")
    return math.sqrt(x)


def _minmax(fn):
    def call(args, name):
        if len(args) < 1:
            raise ValueError(f"{name}() needs at least one argument")
        return float(fn(to_float(a, f"a float argument to {name}()") for a in args))
    return call


def _select(args, name):
    if len(args) not in (3, 4):
        raise ValueError("select() takes 3 or 4 arguments")
    a = _f(args[:1], 1, name)[0]
    rest = args[1:]
    if len(rest) == 2:
        return rest[0] if a < 0 else rest[1]
    return rest[0] if a < 0 else (rest[1] if a == 0 else rest[2])


def _vlength(args, name):
    if len(args) != 1:
        raise ValueError("vlength() takes 1 argument")
    return math.sqrt(sum(c * c for c in _v3(args[0], name)))


def _vnormalize(args, name):
    if len(args) != 1:
        raise ValueError("vnormalize() takes 1 argument")
    v = _v3(args[0], name)
    n = math.sqrt(sum(c * c for c in v))
    if n == 0:                               # POV-Ray warns and goes on with <0, 0, 0>
        raise ClampedArgument(Vector((0.0, 0.0, 0.0)), "Normalizing zero-length vector.")
    return Vector(c / n for c in v)


def _vdot(args, name):
    if len(args) != 2:
        raise ValueError("vdot() takes 2 arguments")
    a, b = _v3(args[0], name), _v3(args[1], name)
    return float(sum(x * y for x, y in zip(a, b)))


def _vcross(args, name):
    if len(args) != 2:
        raise ValueError("vcross() takes 2 arguments")
    a, b = _v3(args[0], name), _v3(args[1], name)
    return Vector((a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]))


def _vrotate(args, name):
    if len(args) != 2:
        raise ValueError("vrotate() takes 2 arguments")
    v, r = _v3(args[0], name), _v3(args[1], name)
    return Vector(Transform.rotate(r).vector(np.asarray(v)))


def _vaxis_rotate(args, name):
    if len(args) != 3:
        raise ValueError("vaxis_rotate() takes 3 arguments")
    v, axis = _v3(args[0], name), _v3(args[1], name)
    angle = math.radians(to_float(args[2], "an angle"))
    n = math.sqrt(sum(c * c for c in axis))
    if n == 0:
        raise ValueError("vaxis_rotate() about a zero-length axis")
    k = [c / n for c in axis]
    c, s = math.cos(angle), math.sin(angle)
    kv = sum(a * b for a, b in zip(k, v))
    kxv = (k[1] * v[2] - k[2] * v[1], k[2] * v[0] - k[0] * v[2], k[0] * v[1] - k[1] * v[0])
    # Rodrigues' formula (x about z by 90 degrees gives y, as POV-Ray)
    return Vector(v[i] * c + kxv[i] * s + k[i] * kv * (1 - c) for i in range(3))


def _vturbulence(args, name):
    """``vturbulence(lambda, omega, octaves, point)``: POV-Ray's turbulence vector at the point
    (the displacement a turbulence warp of amount 1 gives it), octaves held to 1..10."""
    if len(args) != 4:
        raise ValueError("vturbulence() takes 4 arguments (lambda, omega, octaves, point)")
    lam, omega, octaves = _f(args[:3], 3, name)
    point = np.array([_v3(args[3], name)], np.float64)
    octaves = min(max(int(octaves), 1), 10)
    moved = noise.turbulence_warp(point, 1.0, octaves, omega, lam)
    return Vector(moved[0] - point[0])


def _string_args(args, n, name):
    if len(args) != n or not all(isinstance(a, str) for a in args):
        raise ValueError(f"{name}() takes {n} string argument{'s' if n != 1 else ''}")
    return args


def _val(args, name):
    """POV-Ray's val(): C's atof, so the longest number at the start (hexadecimal, inf and nan
    too), else 0."""
    (s,) = _string_args(args, 1, name)
    m = re.match(r"\s*([-+]?)0[xX]((?:[0-9a-fA-F]+\.?[0-9a-fA-F]*|\.[0-9a-fA-F]+)(?:[pP][-+]?\d+)?)", s)
    if m:
        digits = m.group(2)
        value = float.fromhex(digits if "p" in digits.lower() else digits + "p0")
        return -value if m.group(1) == "-" else value
    m = re.match(r"\s*[-+]?(inf(inity)?|nan)", s, re.IGNORECASE)
    if m:
        return float(m.group(0))
    m = re.match(r"\s*[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?", s)
    return float(m.group(0)) if m else 0.0


def _strcmp(args, name):
    """POV-Ray's strcmp(): C's, the difference of the first characters that differ (a string's
    end counting as 0)."""
    a, b = _string_args(args, 2, name)
    for x, y in zip(a + "\0", b + "\0"):
        if x != y:
            return float(ord(x) - ord(y))
    return 0.0


def _bitwise(fn):
    def call(args, name):
        vals = [c_int(x) for x in _f(args, len(args), name)]
        out = vals[0]
        for v in vals[1:]:
            out = fn(out, v)
        return float(out)
    return call


FUNCTIONS = {
    "abs": _math1(abs), "acos": _unit_domain(math.acos), "acosh": _math1(math.acosh),
    "asin": _unit_domain(math.asin), "asinh": _math1(math.asinh), "atan": _math1(math.atan),
    "atanh": _math1(_atanh), "ceil": _math1(np.ceil), "cos": _math1(math.cos),   # C's: ceil(-0.5) is -0
    "cosh": _math1(math.cosh), "degrees": _math1(math.degrees), "exp": _math1(math.exp),
    "floor": _math1(np.floor), "int": _math1(lambda x: float(c_int(x))),
    "ln": _math1(_log(None)), "log": _math1(_log(10)), "radians": _math1(math.radians),
    "sin": _math1(math.sin), "sinh": _math1(math.sinh), "sqrt": _math1(_sqrt),
    "tan": _math1(math.tan), "tanh": _math1(math.tanh),
    "atan2": _math2(_atan2), "pow": _math2(_pow), "mod": _math2(math.fmod),
    "div": _math2(_int_quotient),
    "min": _minmax(min), "max": _minmax(max), "select": _select,
    "vlength": _vlength, "vnormalize": _vnormalize, "vdot": _vdot, "vcross": _vcross,
    "vrotate": _vrotate, "vaxis_rotate": _vaxis_rotate, "vturbulence": _vturbulence,
    "strlen": lambda a, n: float(len(_string_args(a, 1, n)[0])),
    "asc": lambda a, n: float(ord(_string_args(a, 1, n)[0][:1] or "\0")),
    "strcmp": _strcmp,
    "val": _val,
    "bitwise_and": _bitwise(lambda a, b: a & b), "bitwise_or": _bitwise(lambda a, b: a | b),
    "bitwise_xor": _bitwise(lambda a, b: a ^ b),
}


def call(name: str, args: list):
    """A built-in function's value (inf and NaN carried as POV-Ray carries them)."""
    result = FUNCTIONS[name](args, name)
    return finite_result(result) if type(result) is float else result


def finite_result(value: float, what: str = "the expression") -> float:
    """A float result as it is: POV-Ray's expressions carry inf and NaN (the model refuses
    them where a statement hands them to the scene, sdl.finite_model); counted in NON_FINITE,
    extreme ones too (``note_float``)."""
    a = abs(value)
    if not a < EXTREME or (a < _TINY and a != 0.0):
        NON_FINITE.made += 1
    return value


# ------------------------------------------------------------------- strings
# str()'s buffer: a %f text this long or longer is written with %g instead, and one still
# that long is "<invalid>" (POV-Ray's Parse_Str)
STR_BUFFER_LENGTH = 255


def format_f(value: float, width: int, precision: int, conversion: str = "f") -> str:
    """printf %f with a width (negative: zero-padded) and precision (negative: the default),
    as POV-Ray's str() and vstr() build the format."""
    if not math.isfinite(value):     # C prints inf and nan (with the NaN's sign) padded, unzeroed
        text = ("-nan" if math.copysign(1.0, value) < 0 else "nan") if math.isnan(value) else str(value)
        return text.rjust(abs(width))
    spec = "%"
    if width > 0:
        spec += str(width)
    elif width < 0:
        spec += "0" + str(-width)
    if precision >= 0:
        spec += f".{precision}"
    return (spec + conversion) % value


def format_str(value: float, width: int, precision: int) -> str:
    """POV-Ray's str(): %f, else %g where %f would not fit its buffer, else "<invalid>"."""
    for conversion in "fg":
        text = format_f(value, width, precision, conversion)
        if len(text) < STR_BUFFER_LENGTH:
            return text
    return "<invalid>"


# POV-Ray's times are days since 2000-01-01 00:00 UTC, 10957 days after the Unix epoch
_Y2K_DAYS = 365 * 30 + 7
# the longest text datetime() gives (POV-Ray's buffer)
_DATETIME_LENGTH = 200
TIME_T_LIMIT = 2.0 ** 63
# the seconds since 1970 of 1400-01-01 and 10000-01-01 (UTC), boost's calendar's bounds
_DATETIME_FIRST = -17987443200
_DATETIME_END = 253402300800


def days_since_2000() -> float:
    """POV-Ray's ``now``: the current time in days since 2000-01-01 00:00 UTC."""
    return time.time() / 86400.0 - _Y2K_DAYS


def _datetime(args) -> str:
    """``datetime(days [, format])``: the time as strftime writes it in UTC, to the whole second."""
    if len(args) not in (1, 2) or not isinstance(args[0], float) or (len(args) == 2 and not isinstance(args[1], str)):
        raise ValueError("datetime() takes a time (days since 2000) and an optional format string")
    fmt = args[1] if len(args) == 2 else "%Y-%m-%d %H:%M:%SZ"
    if not fmt:
        raise ValueError("Empty format string.")
    if len(fmt) > _DATETIME_LENGTH:
        raise ValueError("Format string too long.")
    seconds = (args[0] + _Y2K_DAYS) * 86400 + 0.5
    if not -TIME_T_LIMIT <= seconds < TIME_T_LIMIT:     # NaN too
        raise ValueError(f"datetime() of {args[0]:g} days: its seconds do not fit POV-Ray's 64-bit time_t, "
                         "so POV-Ray's result is undefined; povc refuses it")
    stamp = math.floor(seconds)
    # boost's calendar, which POV-Ray converts the time with, knows the years 1400 to 9999 only
    if not _DATETIME_FIRST <= stamp < _DATETIME_END:
        raise ValueError("Year is out of valid range: 1400..9999")
    text = time.strftime(fmt, time.gmtime(stamp))
    if not 0 < len(text) < _DATETIME_LENGTH:        # strftime's buffer: POV-Ray's error, not a cut
        raise ValueError("Invalid formatting code in format string, or resulting string too long.")
    return text


def _format_size(value, name: str, what: str, max_length: int) -> int:
    """A width or precision of str()/vstr(): a whole number no larger than a string may be."""
    size = to_float(value, f"a float {what} to {name}()")
    if not abs(size) <= max_length:
        raise ValueError(f"the {what} {size:g} of {name}() would make a string longer than "
                         f"{max_length} characters (Max_String_Length)")
    return int(size)


def string_call(name: str, args: list, *, max_length: int = 16_000_000) -> str:
    """POV-Ray's string functions; no result may be longer than ``max_length`` characters."""
    if name == "str":
        if len(args) != 3:
            raise ValueError("str() takes 3 arguments")
        v = to_float(args[0], "a float argument to str()")
        w, p = (_format_size(a, name, what, max_length) for a, what in zip(args[1:], ("width", "precision")))
        return format_str(v, w, p)
    if name == "vstr":
        if len(args) != 5 or isinstance(args[1], str) or not isinstance(args[2], str):
            raise ValueError("vstr() takes (components, vector, separator, width, precision)")
        n = max(2, min(5, c_int(to_float(args[0]))))        # POV-Ray prints 2 to 5 components
        # a float is one number, the rest zeros (POV-Ray reads vstr's value as an unknown vector)
        v = promote((args[1],) if isinstance(args[1], float) else args[1], n)[:n]
        w, p = (_format_size(a, name, what, max_length) for a, what in zip(args[3:], ("width", "precision")))
        return args[2].join(format_f(c, w, p) for c in v)
    if name == "concat":
        if not all(isinstance(a, str) for a in args):
            raise ValueError("concat() takes string arguments")
        if sum(len(a) for a in args) > max_length:
            raise ValueError(f"concat() would make a string longer than {max_length} characters "
                             "(raise it with Max_String_Length=N)")
        return "".join(args)
    if name == "chr":
        (n,) = _f(args, 1, name)
        code = c_int(n)
        if not 0 <= code <= 65535:            # POV-Ray's strings are of 16-bit characters
            raise ValueError(f"Value {code} cannot be used in chr(...).")
        return chr(code)
    if name == "substr":
        if len(args) != 3 or not isinstance(args[0], str):
            raise ValueError("substr(string, start, length)")
        s = args[0]
        start, length = c_int(to_float(args[1])), c_int(to_float(args[2]))
        if start < 0 or length < 0 or start - 1 + length > len(s):
            raise ValueError("Illegal parameters in substr.")
        if length == 0:
            return ""                          # POV-Ray copies nothing (from anywhere, position 0 too)
        if start == 0:
            raise ValueError(f"substr() from position {start} for {length}: POV-Ray copies from before the "
                             "string, so its result is undefined; povc refuses it")
        return s[start - 1:start - 1 + length]
    if name == "datetime":
        return _datetime(args)
    if name in ("strupr", "strlwr"):
        (s,) = _string_args(args, 1, name)
        return s.upper() if name == "strupr" else s.lower()
    raise ValueError(f"unknown string function {name}()")
