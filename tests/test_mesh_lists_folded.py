"""A mesh2 list written by a loop, read as one MESH_LIST token (sdl.directives.mesh_lists)."""
import numpy as np
import pytest

from sdl import SceneError
from sdl.directives import mesh_lists
from sdl.directives.mesh_lists import folded_list
from sdl.lexer import lex_text, parse_tokens
from sdl.loader import parse_text
from tracer.node import walk

# a 12 x 12 grid of vertices, uv vectors and faces, every list but the vertices written by #while
GRID = """
#declare N = 12;
#declare Cloth = mesh2 {
  vertex_vectors { N*N,
    #local i = 0; #while (i < N) #local j = 0; #while (j < N)
      <i/(N-1), sin(j/3)*0.2, j/(N-1)> #local j = j + 1; #end #local i = i + 1; #end }
  uv_vectors { N*N,
    #local i = 0; #while (i < N) #local j = 0; #while (j < N)
      #if ((j < N-1) | (i < N-1)) <i/(N-1), j/(N-1)>, #else <i/(N-1), j/(N-1)> #end
      #local j = j + 1; #end #local i = i + 1; #end }
  face_indices { 2*(N-1)*(N-1)
    #local i = 0; #while (i < N-1) #local j = 0; #while (j < N-1)
      <i*N+j, i*N+j+1, (i+1)*N+j>, <(i+1)*N+j, i*N+j+1, (i+1)*N+j+1>
      #local j = j + 1; #end #local i = i + 1; #end }
  pigment { uv_mapping checker rgb 1 rgb 0 scale 0.25 }
}
object { Cloth }
mesh2 { vertex_vectors { N*N,
    #local i = 0; #while (i < N) #local j = 0; #while (j < N) <i, 1, j> #local j = j + 1; #end #local i = i + 1; #end }
  face_indices { (N-1)*(N-1),
    #local i = 0; #while (i < N-1) #local j = 0; #while (j < N-1) <i*N+j, i*N+j+1, (i+1)*N+j>,
    #local j = j + 1; #end #local i = i + 1; #end }
  pigment { rgb 1 } }
// faces as shapes.inc's height field macros write them: declared vectors plus an offset
#declare F1 = <0, N, N+1>; #declare F2 = <0, N+1, 1>;
mesh2 { vertex_vectors { N*N,
    #local i = 0; #while (i < N) #local j = 0; #while (j < N) <j, 2, i>, #local j = j + 1; #end #local i = i + 1; #end }
  face_indices { (N-1)*(N-1)*2,
    #local A = 0; #while (A < (N-1)*N) #if (mod(A+1, N)) F1+A, F2+A, #end #local A = A + 1; #end }
  pigment { rgb 1 } }
"""


def _meshes(text):
    return [n for n in walk(parse_text(text).objects) if hasattr(n, "face_vertices")]


def _tokens(text):
    return lex_text(text, "<t>")


def _evaluate(tokens, start):
    from sdl.compiler import Compiler
    return Compiler(width=80, height=60).transform(parse_tokens(tokens, start))


def test_a_loop_written_mesh_is_the_mesh_its_tokens_parse_to(monkeypatch):
    """Folded and parsed token by token, the same vertices, faces and uv coordinates."""
    folded = _meshes(GRID)
    monkeypatch.setattr(mesh_lists, "MIN_LIST_TOKENS", 10 ** 9)     # every list parsed as its tokens
    parsed = _meshes(GRID)
    assert len(folded) == len(parsed) == 3
    for a, b in zip(folded, parsed):
        assert a.face_vertices.shape == b.face_vertices.shape
        assert np.array_equal(a.face_vertices, b.face_vertices)
        assert np.array_equal(a.face_uv, b.face_uv)
        assert np.array_equal(np.asarray(a.vertices), np.asarray(b.vertices))


def test_the_folded_lists_reach_the_parser_as_one_token(monkeypatch):
    seen = []
    original = mesh_lists.folded_list

    def spy(body, size, evaluate):
        token = original(body, size, evaluate)
        seen.append(token is not None)
        return token
    monkeypatch.setattr(mesh_lists, "folded_list", spy)
    _meshes(GRID)
    assert seen == [True] * 7


@pytest.mark.parametrize("text", [
    "3, <0,0,0>, <1,0,0> <0,1,1+1>,",
    "3 <0,0,0> <1,0,0>, <0,1,2>",              # the count without its comma
    "1+2, <0,0,0>, <0,0,1>+<1,0,-1>, <0,1,2>",  # sums of vectors
    "(2 < 3) * 3, <0,0,0>, <1,0,0> - 0, <0,1,(1 > 0) * 2>",   # comparisons in parentheses
])
def test_a_plain_list_folds_to_its_count_and_vectors(text):
    token = folded_list(_tokens(text), 3, _evaluate)
    assert token.type == "MESH_LIST" and token.data[0] == 3.0
    assert np.array_equal(token.data[1], [[0, 0, 0], [1, 0, 0], [0, 1, 2]])


@pytest.mark.parametrize("text", [
    "3, <0,1,2>, 1, <1,2,3>",          # a face's texture index
    "3, <0,1,2> 2, <1,2,3>",           # two values side by side
    "3, <0,1>, <1,2,3>",               # an entry of another size
    "3, 4, <0,1,2>",                   # two values before the first vector
    "<0,1,2>, <1,2,3>",                # no count
    "3, <0,1,2>,, <1,2,3>",            # two commas
    "3, <0,1,2>, <1,2,3>,,",           # two trailing commas
    "3, <0,1,(2>, <1,2,3>",            # a parenthesis left open
    "3, <1, 2 <3, 4>>",                # a vector after a complete component
    "3, <1, 2, x>",                    # a value that fails (a vector for a component)
    "3, <0,1,2",                       # never closed
])
def test_anything_but_the_plain_form_is_left_to_the_parser(text):
    assert folded_list(_tokens(text), 3, _evaluate) is None


def test_an_error_in_a_long_list_is_reported_as_before():
    text = ("mesh2 { vertex_vectors { 3, #local i = 0; #while (i < 40) <i, 0, 0>, #local i = i + 1; #end }"
            " face_indices { 1, <0, 1, 2> } }")
    with pytest.raises(SceneError, match="vertex_vectors has 3 entries but 40 are given"):
        parse_text(text)
