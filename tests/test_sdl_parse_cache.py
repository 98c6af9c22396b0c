"""Parse trees cached by token types, and Lark's parser cached as objects.

A macro or loop body is parsed once and its tree rebuilt around new tokens;
the values must still be the new ones.  The pickled parser must parse alike
in a process with other string hashes (rules cache their hashes).
"""
import os
import subprocess
import sys

from sdl import lexer
from sdl.loader import parse_declarations


def test_same_token_types_new_values():
    lexer._shapes.clear()
    a = lexer.parse_tokens(lexer.lex_text("1 + 2 * x", "<a>"), "expression")
    b = lexer.parse_tokens(lexer.lex_text("4 + 5 * y", "<b>"), "expression")
    leaves = lambda tree: [str(t) for t in tree.scan_values(lambda v: True)]
    assert leaves(a) == ["1", "2", "x"] and leaves(b) == ["4", "5", "y"]
    key = ("expression", tuple(t.type for t in lexer.lex_text("4 + 5 * y", "<b>")))
    assert key in lexer._shapes           # the shape is kept: the next such list is rebuilt, not parsed


def test_a_token_listed_twice_is_not_cached():
    lexer._shapes.clear()
    tokens = lexer.lex_text("3 - 1", "<c>")
    twice = [tokens[0], tokens[1], tokens[0]]           # 3 - 3: one token object, two places
    lexer.parse_tokens(twice, "expression")
    other = lexer.lex_text("7 - 2", "<d>")
    tree = lexer.parse_tokens(other, "expression")
    assert [str(t) for t in tree.scan_values(lambda v: True)] == ["7", "2"]


def test_loops_and_macros_evaluate_with_each_new_value():
    text = """
    #macro Sq(A) (A * A) #end
    #declare S = 0; #declare I = 1;
    #while (I <= 4) #declare S = S + Sq(I) + I / 2; #declare I = I + 1; #end
    """
    assert parse_declarations(text)["S"] == 1 + 4 + 9 + 16 + (1 + 2 + 3 + 4) / 2


def test_pickled_parser_parses_alike_under_other_string_hashes(tmp_path):
    script = ("import sys; from sdl import lexer;"
              "t = lexer.parse_tokens(lexer.lex_text('sphere { <1, 2, 3>, 0.5 pigment { rgb 1 } }', 'x'), 'statement');"
              "print(t.pretty())")
    outs = []
    for seed in ("1", "2", "3"):
        env = dict(os.environ, PYTHONHASHSEED=seed)
        run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env)
        assert run.returncode == 0, run.stderr
        outs.append(run.stdout)
    assert outs[0] == outs[1] == outs[2] and "sphere" in outs[0]
    from sdl import parser_cache
    assert os.path.exists(parser_cache.cache_path(lexer._grammar_text()))
