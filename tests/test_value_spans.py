"""A #declare's value replayed from its source position (sdl.directives.value_spans)."""
import numpy as np
import pytest

from sdl import SceneError
from sdl.directives.collect import Collector
from sdl.directives.value_spans import find_span
from sdl.lexer import lex_text
from sdl.loader import parse_declarations as declared


def _span(text):
    tokens = lex_text(text, "<t>")
    return find_span(tokens, 0, len(tokens))


def test_a_plain_expression_has_a_span_with_its_identifiers():
    span = _span("I + f(J) * <1, K, 2>; more")
    assert span is not None and span.end == 14
    assert span.identifiers == ((0, "I"), (2, "f"), (4, "J"), (10, "K"))
    assert span.depth == 1


@pytest.mark.parametrize("text", [
    "1 B;",                 # a name after a complete operand: a macro call, a new statement
    "I B;",
    "sphere { 0, 1 };",     # a block
    "\"text\";",            # a string literal (its charset)
    "defined(A);",
    "A #if (1) ;",          # a directive
    "C.red;",               # a colour component keyword
    ";",                    # no value
    "1 + 2",                # no ';' in the frame
    "1);",                  # more closing parentheses than opening
])
def test_values_the_stream_must_read_token_by_token_have_no_span(text):
    assert _span(text) is None


def test_a_loop_replays_its_declarations_with_each_pass_values():
    d = declared("#declare S = 0; #declare I = 0;\n"
                 "#while (I < 5) #declare S = S + I * (I + 1); #declare I = I + 1; #end")
    assert d["S"] == sum(i * (i + 1) for i in range(5)) and d["I"] == 5.0


def test_plain_declarations_are_not_read_token_by_token(monkeypatch):
    def refuse(self, after):
        raise AssertionError(f"read token by token at {after.line}:{after.column}")
    monkeypatch.setattr(Collector, "collect_value", refuse)
    d = declared("#declare I = 0;\n#while (I < 4) #declare I = I + 1; #local V = <I, 2*I, 0>; #end")
    assert d["I"] == 4.0 and tuple(d["V"]) == (4.0, 8.0, 0.0)


def test_an_identifier_that_is_not_a_plain_value_is_read_token_by_token():
    # the same #local once with a float, once with a vector and once with a texture
    d = declared("#macro Get(V) #local W = V; W #end\n"
                 "#declare T = texture { pigment { rgb 1 } }\n"
                 "#declare A = Get(2); #declare C = Get(<1, 2, 3>); #declare D = Get(T);\n")
    assert d["A"] == 2.0 and tuple(d["C"]) == (1.0, 2.0, 3.0)
    assert type(d["D"]).__name__ == "Texture"


def test_a_macro_parameter_that_is_a_macro_in_a_later_call():
    d = declared("#macro Seven() 7 #end\n"
                 "#macro Twice(V) #local W = V; W * 2 #end\n"
                 "#declare A = Twice(3); #declare B = Twice(Seven());\n")
    assert d["A"] == 6.0 and d["B"] == 14.0


def test_an_undeclared_name_in_a_replayed_value_is_placed():
    with pytest.raises(SceneError) as e:
        declared("#declare I = 0;\n#while (I < 3)\n  #declare I = I + J;\n#end\n", "s.pov")
    assert (e.value.line, e.value.column) == (3, 20) and "unknown identifier 'J'" in str(e.value)


def test_the_local_scope_of_a_replayed_value_is_kept():
    d = declared("#declare X = 1;\n#macro M(N) #local X = N * 10; X #end\n"
                 "#declare A = M(2); #declare B = X;\n")
    assert d["A"] == 20.0 and d["B"] == 1.0


# -- parenthesised spans (conditions, macro arguments), rand() draws, identifiers of any value --

def _sequence(seed, count):
    """POV-Ray 3.7's rand() sequence of stream seed(seed) (the oracle: its formula, written again)."""
    state, out = seed & 0xFFFFFFFF, []
    for _ in range(count):
        state = (state * 1812433253 + 12345) & 0xFFFFFFFF
        out.append(state / 4294967295.0)
    return out


def test_paren_span_ends_at_its_closing_parenthesis():
    tokens = lex_text("(I < f(J)) #declare", "<t>")
    span = find_span(tokens, 0, len(tokens), parenthesised=True)
    assert span is not None and span.end == span.after == 8
    assert [name for _, name in span.identifiers] == ["I", "f", "J"] and span.depth == 2


def test_rand_in_a_span_is_a_draw_not_an_identifier():
    tokens = lex_text("rand(S) * 2 + rand(0);", "<t>")
    span = find_span(tokens, 0, len(tokens))
    assert span.draws == (0, 7) and span.identifiers == ()


def test_conditions_and_macro_arguments_are_not_read_token_by_token(monkeypatch):
    def refuse(self, opener, open_type, close_type):
        raise AssertionError(f"read token by token at {opener.line}:{opener.column}")
    monkeypatch.setattr(Collector, "_collect_balanced", refuse)
    d = declared("#declare I = 0; #declare N = 0;\n#macro Add(A, B) #declare N = N + A * B; #end\n"
                 "#while (I < 4) #if (I > 0) Add(I, 2) #end #declare I = I + 1; #end")
    assert d["I"] == 4.0 and d["N"] == 2.0 * (1 + 2 + 3)


def test_replayed_draws_come_in_the_streams_order():
    d = declared("#declare S = seed(11); #declare I = 0;\n"
                 "#while (I < 3) #declare V = <rand(S), rand(S) * 2, rand(S) - rand(S)>;\n"
                 "  #if (rand(S) < 2) #declare W = rand(S); #end #declare I = I + 1; #end")
    r = _sequence(11, 18)[12:]              # the third pass's six draws
    assert tuple(d["V"]) == (r[0], r[1] * 2, r[2] - r[3]) and d["W"] == r[5]


def test_a_span_that_cannot_be_replayed_draws_nothing_before_it_is_read():
    # M() is a macro: the value is read token by token, and its rand(S) drawn once, not twice
    d = declared("#declare S = seed(3);\n#macro M() 1 #end\n"
                 "#declare A = rand(S) + M();\n#declare B = rand(S);\n")
    first, second = _sequence(3, 2)
    assert d["A"] == first + 1 and d["B"] == second


def test_a_declared_object_in_a_span_is_passed_as_it_is():
    # trace() runs as an expression program; its normal goes to N on every pass
    d = declared("#declare O = sphere { 0, 1 }\n#declare I = 0; #declare N = <0, 0, 0>;\n"
                 "#while (I < 1) #declare Q = O; #declare P = trace(O, <I, 0, -5>, z, N);\n"
                 "  #declare I = I + 0.5; #end")
    assert d["Q"] is d["O"]
    expected = (0.5, 0.0, -0.75 ** 0.5)
    assert np.allclose(tuple(d["P"]), expected) and np.allclose(tuple(d["N"]), expected)
