"""``matrix <...>``'s inverse is POV-Ray's own, by cofactors (MInvers), to the bit: a point moved
by ``transform { matrix <...> inverse }`` in POV-Ray (a vector function, printed to 17 decimals)
is the point moved by povc's inverse, summed in POV-Ray's order, for 12 matrices of which
numpy's LAPACK inverse misses every one in the last digits.  trace()'s normals under a matrix
read the same inverse (sdl/compiler/pov_transforms.py)."""
import random

import numpy as np

from debug_output import povc_lines, povray_lines, write_scene
from tracer.transform import Transform, cofactor_inverse


def _matrices():
    rng = random.Random(7)
    return [[round(rng.uniform(-2, 2), 1) for _ in range(12)] for _ in range(12)]


POINT = (0.3, -0.7, 1.1)


def _scene():
    lines = ["#version 3.7;"]
    for k, values in enumerate(_matrices()):
        lines.append(f"#declare F{k} = function {{ transform {{ matrix <{', '.join(map(str, values))}> inverse }} }}")
        lines.append(f'#declare P = F{k}({POINT[0]}, {POINT[1]}, {POINT[2]}); '
                     f'#debug concat("|", vstr(3, P, ",", 0, 17), "\\n")')
    return "\n".join(lines) + "\n"


def _moved_by_inverse(values):
    """POV-Ray's MInvTransPoint of POINT: x, y, z times the inverse's rows, then its last row."""
    inverse = Transform.from_pov_matrix(values).inverse.T        # back to POV-Ray's row-vector layout
    x, y, z = POINT
    return [x * inverse[0][j] + y * inverse[1][j] + z * inverse[2][j] + inverse[3][j] for j in range(3)]


def test_the_matrix_inverse_is_povrays_to_the_bit(povray, tmp_path):
    scene = write_scene(tmp_path, "inverse.pov", _scene())
    expected = povray_lines(povray, scene)
    ours = ["|" + ",".join("%.17f" % c for c in _moved_by_inverse(v)) for v in _matrices()]
    assert len(expected) == 12 and ours == expected
    assert povc_lines(scene) == expected        # the transform function sums as MTransPoint does


def test_lapack_would_differ_and_the_cofactor_inverse_inverts():
    for values in _matrices():
        t = Transform.from_pov_matrix(values)
        assert np.allclose(t.inverse @ t.matrix, np.eye(4), atol=1e-12)
    m = Transform.from_pov_matrix(_matrices()[0]).matrix
    assert not np.array_equal(np.linalg.inv(m), np.array(cofactor_inverse(m.T.tolist())).T)
