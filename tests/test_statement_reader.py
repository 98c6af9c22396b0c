"""CSG members parsed and built one at a time as they are read (sdl/statement_reader.py)."""
import numpy as np
import pytest

from sdl import SceneError, parse_text
from sdl import lexer
from sdl.lexer import PovToken
from sdl.statement_reader import BUILT_OBJECT, StatementReader
from tracer.csg import Union


def _longest_parse(monkeypatch):
    """Record the length of every token list the LALR parser is handed."""
    lengths = []
    parser = lexer.token_parser()
    original = parser.parse

    def parse(tokens, start=None):
        lengths.append(len(tokens))
        return original(tokens, start=start)

    monkeypatch.setattr(parser, "parse", parse)
    lexer._shapes.clear()
    return lengths


LOOP_UNION = """
#declare R = seed(3);
union {
#declare I = 0;
#while (I < 200)
  sphere { <rand(R), rand(R), rand(R)> * 10, 0.1 }
  #declare I = I + 1;
#end
  pigment { rgb <1, 0.5, 0.25> }
}
"""


def test_a_loop_union_is_never_parsed_whole(monkeypatch):
    lengths = _longest_parse(monkeypatch)
    scene = parse_text(LOOP_UNION, "t.pov")
    (union,) = scene.objects
    assert isinstance(union, Union) and len(union.children()) == 200
    # each member is parsed alone (about 30 tokens) and the union over one token per member:
    # the 200 members' ~6000 tokens never reach the parser in one list
    assert max(lengths) < 260
    # members after the first share its parse shape: the parser runs a few times, not 200
    assert len(lengths) < 20


def test_members_keep_their_values_order_and_inherited_texture():
    scene = parse_text("union { sphere { <1, 2, 3>, 0.5 } box { -1, 1 translate x }"
                       " union { sphere { 0, 2 } } pigment { rgb <0, 1, 0> } }", "t.pov")
    (union,) = scene.objects
    first, box, inner = union.children()
    assert np.allclose(first.transform.point(np.array([[0.0, 0, 0], [1, 0, 0]])), [[1, 2, 3], [1.5, 2, 3]])
    assert type(box).__name__ == "Box" and isinstance(inner, Union)
    assert union.texture is not None and np.allclose(union.texture.pigment.color[:3], [0, 1, 0])
    assert first.texture is None and box.texture is None       # inherited from the union, as before


def test_a_light_inside_a_union_still_lights_the_scene():
    scene = parse_text("union { light_source { <0, 5, 0> rgb 1 } sphere { 0, 1 } translate x }", "t.pov")
    assert len(scene.lights) == 1
    assert np.allclose(scene.lights[0].location, [1, 5, 0])


@pytest.mark.parametrize("text, message", [
    # the CSG's own complaint about a member names the member's keyword's place
    ("difference {\n  box { 0, 1 }\n  sphere { 0, 1 no_image }\n}",
     "t.pov:3:3: no_image or no_reflection on a member of difference is not supported yet "
     "(on the whole object it is)"),
    # a syntax error inside a member, at its token
    ('union { sphere { 0, 1 } sphere { "a", 1 } }',
     't.pov:1:34: expected a vector expression but found string "a"'),
    # a member without its brace
    ("union { sphere 1 }", "t.pov:1:16: expected '{' but found '1'"),
    # a member after the union's modifiers (the message names '}' alone, or '}' or ')' after an
    # earlier error in the same process, as before members were built alone)
    ("union { sphere { 0, 1 } translate x sphere { 0, 1 } }", "t.pov:1:37: expected '}'"),
    # a semantic error inside a nested CSG's member
    ("union { object { union { sphere { 0, 1 open } } } }", "t.pov:1:40: 'open' applies only to cylinder and cone"),
])
def test_errors_keep_their_place(text, message):
    with pytest.raises(SceneError) as e:
        parse_text(text, "t.pov")
    assert str(e.value).startswith(message)


class _Tokens:
    """A stand-in directive stream over a fixed token list."""

    def __init__(self, types):
        self.tokens = [PovToken(t, t.lower(), 1, i + 1, "t.pov") for i, t in enumerate(types)]

    def next(self):
        return self.tokens.pop(0) if self.tokens else None

    def check_clock(self, tok):
        pass

    def check_nesting(self, tok, depth):
        pass

    def read_mesh_list(self, out):
        pass


def test_only_direct_members_of_csg_bodies_are_built():
    built = []
    stream = _Tokens(["OBJECT", "LBRACE", "UNION", "LBRACE", "SPHERE", "LBRACE", "NUMBER", "RBRACE",
                      "BOX", "LBRACE", "PIGMENT", "LBRACE", "RBRACE", "RBRACE",
                      "CLIPPED_BY", "LBRACE", "SPHERE", "LBRACE", "RBRACE", "RBRACE",
                      "RBRACE", "RBRACE", "SPHERE"])
    reader = StatementReader(stream, lambda tokens: built.append([t.type for t in tokens]) or len(built))
    tokens = reader.statement()
    assert [t.type for t in tokens] == ["OBJECT", "LBRACE", "UNION", "LBRACE", BUILT_OBJECT, BUILT_OBJECT,
                                        "CLIPPED_BY", "LBRACE", "SPHERE", "LBRACE", "RBRACE", "RBRACE",
                                        "RBRACE", "RBRACE"]
    assert built == [["SPHERE", "LBRACE", "NUMBER", "RBRACE"],
                     ["BOX", "LBRACE", "PIGMENT", "LBRACE", "RBRACE", "RBRACE"]]
    assert [t.data for t in tokens if t.type == BUILT_OBJECT] == [1, 2]
    assert tokens[4].column == 5              # a built member has its keyword's place
    assert [t.type for t in reader.statement()] == ["SPHERE"]


def test_a_declared_loop_union_is_built_member_by_member(monkeypatch):
    lengths = _longest_parse(monkeypatch)
    text = LOOP_UNION.replace("union {", "#declare U = union {", 1) + "object { U translate x }\n"
    scene = parse_text(text, "t.pov")
    (placed,) = scene.objects
    (union,) = placed.children()             # an Instance of the declared union
    assert isinstance(union, Union) and len(union.children()) == 200
    assert max(lengths) < 260


@pytest.mark.parametrize("text, message", [
    # a keyword povc lacks inside a declared union's member: an error only where the union is used
    ("#declare U = union { composite { sphere { 0, 1 } } sphere { 0, 1 } }\nsphere { 0, 1 }", None),
    ("#declare U = union { composite { sphere { 0, 1 } } sphere { 0, 1 } }\nobject { U }",
     "t.pov:2:10: 'composite' is a POV-Ray keyword povc does not support yet (in 'U', declared at t.pov:1:22)"),
    ("#declare U = union { sphere { 0, 1 } sphere { 0, 1 open } }\nobject { U }",
     "t.pov:1:52: 'open' applies only to cylinder and cone"),
])
def test_declared_unions_fail_as_before(text, message):
    if message is None:
        assert len(parse_text(text, "t.pov").objects) == 1
        return
    with pytest.raises(SceneError) as e:
        parse_text(text, "t.pov")
    assert str(e.value) == message
