"""The parse's fast paths give what the ordinary evaluation gives (sdl/directives/intrinsics.py's
plain ``rand(S)``, sdl/directives/stream.py's plain identifiers, sdl/values.py's arithmetic)."""
import pytest

from sdl import SceneError, parse_text
from sdl.loader import parse_declarations
from sdl.values import Color, Vector, binary


def _draws(argument):
    text = f"""#declare S = seed(42);
#declare A = array[20];
#for (I, 0, 19)
  #declare A[I] = rand({argument});
#end
"""
    return parse_declarations(text, "t.pov")["A"].items


def test_rand_of_a_plain_stream_draws_povrays_sequence():
    # (S + 0) goes through the ordinary evaluation; (S) and (0) through the fast path
    assert _draws("S") == _draws("S + 0") == _draws("0")
    assert _draws("S")[:2] != _draws("S")[1:3]


def test_rand_of_a_vector_is_still_reported_at_its_argument():
    with pytest.raises(SceneError) as e:
        parse_text("#declare S = seed(1);\n#declare V = <1, 2, 3>;\n#declare R = rand(V);\n", "t.pov")
    assert str(e.value).startswith("t.pov:3:") and "rand() needs a float" in str(e.value)


def test_rand_without_a_seed_is_still_refused():
    with pytest.raises(SceneError) as e:
        parse_text("#declare R = rand(3);\n", "t.pov")
    assert "rand() needs a random stream made by seed()" in str(e.value)


@pytest.mark.parametrize("a, b", [
    (2.0, Vector((1, 2, 3))), (Vector((1, 2, 3)), 0.5), (Vector((1, 2)), Vector((3, 4))),
    (Vector((1, 2)), Vector((3, 4, 5))), (Color((1, 0, 0, 0, 0)), 2.0), (Vector((1, 2, 3)), Color()),
])
@pytest.mark.parametrize("op", ["add", "sub", "mul", "div", "lt", "eq"])
def test_arithmetic_promotes_as_povray(op, a, b):
    result = binary(op, a, b)
    n = 5 if Color in (type(a), type(b)) else max(len(x) if not isinstance(x, float) else 1 for x in (a, b))
    pad = lambda v: (v,) * n if isinstance(v, float) else tuple(v) + (0.0,) * (n - len(v))
    from sdl.values import BINARY
    assert tuple(result) == tuple(float(BINARY[op](x, y)) for x, y in zip(pad(a), pad(b)))
    assert type(result) is (Color if Color in (type(a), type(b)) else Vector)


@pytest.mark.parametrize("v", [0.5, -2.0, (1.0, 2.0, -3.0), (1e-300, -0.5, 7.0), [4.0]])
def test_scale_and_translate_are_the_plain_matrices(v):
    import numpy as np

    from tracer.transform import Transform
    s = np.broadcast_to(np.asarray(v, dtype=np.float64), (3,))
    scale = Transform.scale(v)
    assert np.array_equal(scale.matrix, np.diag([*s, 1.0])) and np.array_equal(scale.inverse, np.diag([*(1 / s), 1.0]))
    t = np.asarray(v, dtype=np.float64)
    move = Transform.translate(v)
    want = np.eye(4)
    want[:3, 3] = t
    assert np.array_equal(move.matrix, want) and np.array_equal(move.inverse @ move.matrix, np.eye(4))
    assert np.array_equal(np.signbit(move.inverse[:3, 3]), np.signbit(-np.broadcast_to(t, (3,))))


def test_a_zero_scale_is_singular():
    from tracer.transform import SingularTransformError, Transform
    with pytest.raises(SingularTransformError):
        Transform.scale((1.0, -0.0, 2.0))
