"""Directive expressions run from their cached parse shape (sdl/expression_programs.py)."""
import math

import pytest

from sdl import SceneError, parse_text
from sdl import expression_programs
from sdl.loader import parse_declarations
from sdl.values import Vector

LOOP = """
#declare I = 0;
#declare A = <0, 0, 0>;
#declare S = 0;
#while (I < 50)
  #declare A = A + <1, 2, 3> * I - x;
  #declare S = S + sin(radians(I * 10)) * (I > 20) + vlength(<I, 0, 0>);
  #declare I = I + 1;
#end
"""


def test_a_loop_evaluates_each_expression_shape_by_program(monkeypatch):
    parses = []
    original = expression_programs.parse_tokens
    monkeypatch.setattr(expression_programs, "parse_tokens",
                        lambda tokens, start: parses.append(start) or original(tokens, start))
    names = parse_declarations(LOOP, "t.pov")
    total = sum(i for i in range(50))
    assert names["A"] == Vector((total - 50, 2 * total, 3 * total))
    expected = sum(math.sin(math.radians(i * 10)) * (i > 20) + i for i in range(50))
    assert names["S"] == pytest.approx(expected, abs=1e-9)
    # each distinct expression is parsed once, then run as a program: not once per pass
    assert len(parses) < 12


def test_an_error_in_a_program_is_reported_at_its_token():
    text = "#declare I = 0;\n#while (I < 4)\n  #declare X = sqrt(1 - I);\n  #declare I = I + 1;\n#end"
    with pytest.raises(SceneError) as e:
        parse_text(text, "t.pov")
    assert str(e.value) == "t.pov:3:16: sqrt of negative number -1.000000"


def test_only_pure_rules_become_programs():
    method = lambda rule: (lambda children: children)
    assert expression_programs._compile(("add", [("number", [0]), ("number", [2])]), method) is not None
    # a pigment is no expression: left to the compiler
    assert expression_programs._compile(("add", [("number", [0]), ("pigment", [2])]), method) is None


def test_a_ternary_in_a_loop_still_evaluates_one_branch():
    text = "#declare N = 3;\n#declare T = 0;\n#while (N >= 0)\n  #declare T = T + (N = 0 ? 0 : 1 / N);\n" \
           "  #declare N = N - 1;\n#end"
    assert parse_declarations(text, "t.pov")["T"] == pytest.approx(1 / 3 + 1 / 2 + 1)


def test_a_ternary_program_runs_only_the_chosen_branch():
    runs = []
    method = lambda rule: (lambda children: runs.append(children[0]) or children[0])
    program = expression_programs._compile(
        ("ternary", [("number", [0]), ("number", [1]), ("number", [2])]), method)
    assert program is not None
    tokens = [type("T", (), {"data": d})() for d in (1.0, 10.0, 20.0)]
    assert program(tokens) == 10.0
    tokens[0].data = 0.0
    assert program(tokens) == 20.0


def test_a_ternary_whose_condition_is_not_a_float_is_reported_at_its_place():
    text = "#declare I = 0;\n#while (I < 2)\n  #declare X = (I < 1 ? 1 : 2) + (<I, 1> ? 1 : 2);\n" \
           "  #declare I = I + 1;\n#end"
    with pytest.raises(SceneError) as e:
        parse_text(text, "t.pov")
    assert "a conditional (?:) must evaluate to a float" in str(e.value)
    assert str(e.value).startswith("t.pov:3:")


def test_operators_of_floats_and_vectors_in_one_program():
    # the same shapes run with floats, then vectors, then a colour: each as the ordinary rules give it
    text = """#declare C = rgb <1, 0.5, 0>;
#macro F(V) (<1, 2, 3> * (V * 2 - 1 < 3) + V / 2) #end
#declare R0 = F(1);
#declare R1 = F(<1, 2, 3>);
#declare R2 = F(C);
"""
    names = parse_declarations(text, "t.pov")
    r = [names["R0"], names["R1"], names["R2"]]
    assert r[0] == Vector((1.5, 2.5, 3.5))
    assert r[1] == Vector((1.5, 1.0, 1.5))
    assert tuple(r[2]) == (1.5, 2.25, 3.0, 0.0, 0.0)
    assert type(r[2]).__name__ == "Color"
