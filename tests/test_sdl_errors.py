"""Every problem in a scene is a SceneError at FILE:LINE:COL of the offending token."""
import pytest

from sdl import SceneError, load_scene, parse_text
from sdl.errors import EXAMPLES
from sdl.lexer import lex_text, token_parser

# malformed scene -> the exact message POV-Ray users should see
CASES = [
    ("sphere { 0, 1\nsphere { 0, 1 } }", "t.pov:2:1: expected '}' but found 'sphere'"),
    ('sphere { "a", 1 }', 't.pov:1:10: expected a vector expression but found string "a"'),
    ("sphere { 0, Foo }", "t.pov:1:13: unknown identifier 'Foo'"),
    ("\n  composite { 1 }", "t.pov:2:3: 'composite' is a POV-Ray keyword povc does not support yet"),
    ("sphere { 0, 1 normal { ripples frobnicate } }", "t.pov:1:32: unknown identifier 'frobnicate'"),
    ("sphere { 0, 1 normal { ripples size 2 } }", "t.pov:1:37: 'size' is a modifier of facets only, not of ripples"),
    ("sphere { 0, 1 cutaway_textures }",
     "t.pov:1:15: cutaway_textures can only be used with intersection and difference."),
    ("union { sphere { 0, 1 } sphere { x, 1 } cutaway_textures }",
     "t.pov:1:41: cutaway_textures can only be used with intersection and difference."),
    ("sphere { 0, 1 } }", "t.pov:1:17: expected an object, camera, light_source or other statement but found '}'"),
    ("#declare X = ln(0);", "t.pov:1:14: ln of negative number 0.000000"),
    # (a matrix of zero columns: POV-Ray warns and makes them 1, tests/test_degenerate.py)
    ("sphere { 0, <1, 2, 3> }", "t.pov:1:14: expected a float but found a vector"),
    ("#declare S = sphere { 0, 1 }\nsphere { S, 1 }",
     "t.pov:2:10: expected a vector expression but found object identifier 'S'"),
    ("sphere { 0, 1 2 }", "t.pov:1:15: expected an object modifier or '}' but found '2'"),
    ("sphere { 0, 1 open }", "t.pov:1:15: 'open' applies only to cylinder and cone"),
    ("#macro M(A) sphere { 0, A } #end\nM(1, 2)", "t.pov:2:1: macro 'M' takes 1 argument but was given 2"),
    ("#if (1)\nsphere { 0, 1 }", "t.pov:1:2: #if has no matching #end"),
    ("#end", "t.pov:1:2: #end without an open #if, #while, #for or #switch"),
    ('#error "stop here"', "t.pov:1:2: stop here"),
    ("#declare X = ;", "t.pov:1:14: expected a value before ';'"),
    ("/* open", "t.pov:1:1: unterminated comment"),
    ("sphere { 0, 1 $ }", "t.pov:1:15: unexpected character '$'"),
    ("camera { location 0 look_at 0 }", "t.pov:1:1: camera location and look_at point must be different"),
    ("#macro F(N) F(N + 1) #end\n#declare X = F(1);", "t.pov:1:13: macro 'F' nests too deeply (more than 1000 calls)"),
    ("#declare A = sqrt(-1);", "t.pov:1:14: sqrt of negative number -1.000000"),
    ("#foo", "t.pov:1:2: unknown directive '#foo'"),
    ('#declare x = 1;', "t.pov:1:10: cannot #declare 'x': it is a POV-Ray keyword"),
]


@pytest.mark.parametrize("src, expected", CASES)
def test_error_messages(src, expected):
    with pytest.raises(SceneError) as e:
        parse_text(src, "t.pov")
    assert str(e.value) == expected
    assert str(e.value) == f"{e.value.filename}:{e.value.line}:{e.value.column}: {e.value.message}"


def test_error_inside_an_include_reports_the_included_file(tmp_path):
    (tmp_path / "bad.inc").write_text("#declare A = 1;\n\n  sphere { 0, Missing }\n")
    (tmp_path / "scene.pov").write_text('#include "bad.inc"\n')
    with pytest.raises(SceneError) as e:
        load_scene(tmp_path / "scene.pov")
    assert e.value.filename.endswith("bad.inc") and (e.value.line, e.value.column) == (3, 15)


def test_error_in_a_macro_body_reports_the_body_line(tmp_path):
    (tmp_path / "scene.pov").write_text("#macro Make(R)\n  sphere { 0, R\n    wobble }\n#end\nMake(1)\n")
    with pytest.raises(SceneError) as e:
        load_scene(tmp_path / "scene.pov")
    assert (e.value.line, e.value.column) == (3, 5)
    assert e.value.message == "unknown identifier 'wobble'"


def test_missing_scene_file():
    with pytest.raises(SceneError):
        load_scene("/nonexistent/scene.pov")


def test_every_example_snippet_is_malformed():
    """The example table is only useful if each snippet fails to parse."""
    for message, snippets in EXAMPLES:
        for snippet in snippets:
            with pytest.raises(SceneError) as e:
                parse_text(snippet, "ex.pov")
            assert e.value.filename == "ex.pov"


@pytest.mark.parametrize("src", ["sphere {", "union { sphere { 0, 1 }", "#declare", "#while (", "#macro M(",
                                 "camera { angle 200 }", "#for (I, 1)", "#include 3", "box { 0, 1 rotate }",
                                 "#declare A = 1; #declare B = A.x;", "object { 1 }", "#switch (x) #end"])
def test_bad_input_never_escapes_as_another_exception(src):
    with pytest.raises(SceneError):
        parse_text(src, "t.pov")
