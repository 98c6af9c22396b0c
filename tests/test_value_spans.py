"""A #declare's value replayed from its source position (sdl.directives.value_spans)."""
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
