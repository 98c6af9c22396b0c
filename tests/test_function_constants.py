"""Non-finite constants in ``function { }`` as POV-Ray's function compiler treats them: a sub-tree
of constants is folded as C computes it (``function { 1/0 }`` is inf, ``0/0`` -nan), a call's
first argument too, but its later arguments are not optimised; a division whose divisor is then
the constant 0 (``x/0``, ``max(x, 1/0)``) is POV-Ray's parse error "Division by zero.", while
``1/(1-1)`` in a later argument is computed when the function runs.  Compared with POV-Ray 3.7."""

import pytest

from debug_output import povc_lines, povray_lines, povray_log, write_scene
from sdl import SceneError, parse_text

HEAD = '''#version 3.7;
#declare G2 = function(a, b) { a + b }
'''

BODIES = ['1/0',
          '1/0 + x',
          '-1/0 * x',
          '0/0 + x',
          '-(0/0) + x',
          'x/(0/0)',
          'exp(1000) + x',
          '1e200*1e200 + x',
          'sin(1/0) + x',
          'select(1/0, x, 2)',
          'max(1/0, x)',
          'x*(2/(1-1))',
          'G2(x, 1/(1-1))',
          '1/(x-x)',
          'mod(x, 0)',
          '2/0*x']
COMPUTED = HEAD + "".join(f"#declare F{k} = function(x) {{ {body} }}\n"
                          f'#debug concat("|", str(F{k}(1), 0, -1), "\\n")\n' for k, body in enumerate(BODIES))


def test_constants_fold_as_povray_computes_them(povray, tmp_path):
    scene = write_scene(tmp_path, "computed.pov", COMPUTED)
    expected = povray_lines(povray, scene)
    assert len(expected) == 16 and expected[0] == "|inf" and expected[3] == "|-nan"
    assert povc_lines(scene) == expected


REFUSED = ["function(x) { x/0 }", "function(x) { 0*x/0 }", "function(x) { max(x, 1/0) }",
           "function(x) { G2(x, abs(1/0)) }", "function(x) { G2(abs(x/0), 1) }"]


@pytest.mark.parametrize("function", REFUSED)
def test_a_division_by_the_constant_0_is_refused_as_povray(povray, tmp_path, function):
    text = HEAD + f"#declare F = {function}\n"
    if function == REFUSED[2]:           # POV-Ray's own verdict, once (a run costs a start of POV-Ray)
        scene = write_scene(tmp_path, "refused.pov", text)
        log = povray_log(povray, scene)
        assert "line 3: Parse Error: Division by zero." in log
    with pytest.raises(SceneError) as e:
        parse_text(text, "t.pov")
    assert e.value.line == 3 and e.value.message.startswith("Division by zero."), e.value


REDECLARED = [
    ("#declare F = function { x }\n#declare F = function { y }", 10),
    ("#declare F = function { x }\n#macro M() #local F = 2; #end M()", 19),
    ("#declare P = function { pigment { rgb 1 } }\n#declare P = 1;", 10),
]


@pytest.mark.parametrize("text, column", REDECLARED, ids=[r[0].splitlines()[1] for r in REDECLARED])
def test_a_function_is_not_redeclared_as_in_povray(povray, tmp_path, text, column):
    """POV-Ray's Parse_Declare refuses a visible function's name (#local too) until it is #undef'd."""
    if text == REDECLARED[0][0]:         # POV-Ray's own verdict, once
        scene = write_scene(tmp_path, "redeclared.pov", text)
        log = povray_log(povray, scene)
        assert "line 2: Parse Error: Redeclaring functions is not allowed" in log
    with pytest.raises(SceneError) as e:
        parse_text(text, "t.pov")
    assert (e.value.line, e.value.column) == (2, column), e.value
    assert e.value.message == "Redeclaring functions is not allowed - #undef the function first!"
    parse_text(text.replace("\n", "\n#undef F\n#undef P\n", 1), "t.pov")     # after #undef it may
