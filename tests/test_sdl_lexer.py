"""Lexing: comments, numbers, strings, keywords, and per-file token caching."""
import pytest

from sdl import SceneError, parse_text
from sdl.lexer import lex_file, lex_text


def types(text):
    return [t.type for t in lex_text(text, "t.pov")]


def test_line_and_nested_block_comments_are_ignored():
    assert types("sphere // a comment { \n /* outer /* inner */ still comment */ {") == ["SPHERE", "LBRACE"]


def test_unterminated_block_comment_is_reported():
    with pytest.raises(SceneError) as e:
        lex_text("sphere\n  /* never closed", "t.pov")
    assert str(e.value) == "t.pov:2:3: unterminated comment"


@pytest.mark.parametrize("text, value", [("1", 1.0), (".5", 0.5), ("1e-3", 1e-3), ("2.", 2.0),
                                         ("3.25E2", 325.0)])
def test_numbers(text, value):
    (tok,) = lex_text(text, "t.pov")
    assert tok.type == "NUMBER" and tok.data == value


def test_strings_keep_escapes_as_text():
    (tok,) = lex_text(r'"a\"b\\c\n"', "t.pov")
    assert tok.type == "STRING" and tok.data == 'a"b\\c\n'


def test_keywords_identifiers_and_locations():
    toks = lex_text("sphere\n  Spheres colour", "scene.pov")
    assert [t.type for t in toks] == ["SPHERE", "IDENTIFIER", "COLOUR"]
    assert (toks[1].filename, toks[1].line, toks[1].column) == ("scene.pov", 2, 3)


def test_files_are_lexed_once(tmp_path):
    f = tmp_path / "a.pov"
    f.write_text("sphere { 0, 1 }")
    assert lex_file(str(f)) is lex_file(str(f))


def test_comments_inside_a_scene():
    scene = parse_text("/* a /* nested */ comment */ sphere { 0, 1 } // trailing\n")
    assert len(scene.objects) == 1


def test_tokens_are_larks_own_lexers():
    """povc's scan of the grammar's terminals gives Lark's own lexer's tokens exactly: types,
    texts, lines and columns (on POV-Ray's includes and the project's scenes)."""
    import copy
    import glob

    from lark.exceptions import UnexpectedCharacters
    from lark.lexer import BasicLexer, LexerThread

    from sdl import lexer as lx

    larks_own = BasicLexer(copy.copy(lx.token_parser().lexer_conf))
    # a sample, for the suite's time (all of them, and POV-Ray's scenes, agreed when it was written)
    files = sorted(glob.glob("/usr/share/povray-3.7/include/*.inc"))[::5] + sorted(glob.glob("scenes/*.pov"))[::12]
    assert len(files) > 12, "POV-Ray's include files are needed (make povray)"
    kinds, compared = set(), 0
    for f in files:
        text = open(f, encoding="utf-8", errors="replace").read()
        if any(m for m in lx.mesh_lists(text, f)):
            continue                  # a long mesh2 list is one token of povc's own
        try:
            want = [(t.type, str(t), t.line, t.column, t.start_pos)
                    for t in LexerThread.from_text(larks_own, text).lex(None)]
        except UnexpectedCharacters:
            continue                  # a character no terminal matches (the test below)
        compared += 1
        got = [(t.type, str(t), t.line, t.column, t.start_pos) for t in lx.lex_text(text, f)]
        assert got == want, f
        kinds |= {t[0] for t in got}
    assert compared > 12 and {"IDENTIFIER", "BOX", "CYLINDER", "PIGMENT", "FINISH", "STRING", "NUMBER"} <= kinds


def test_characters_no_terminal_matches_are_tokens_of_their_own():
    toks = lex_text("sphere @ {\n  `1 }", "t.pov")
    assert [(t.type, str(t), t.line, t.column) for t in toks] == [
        ("SPHERE", "sphere", 1, 1), ("BAD_CHARACTER", "@", 1, 8), ("LBRACE", "{", 1, 10),
        ("BAD_CHARACTER", "`", 2, 3), ("NUMBER", "1", 2, 4), ("RBRACE", "}", 2, 6)]


def test_an_unterminated_string_is_reported_at_its_quote():
    with pytest.raises(SceneError) as e:
        lex_text('sphere {\n  "never closed', "t.pov")
    assert str(e.value) == "t.pov:2:3: unterminated string"


def test_no_terminal_looks_behind():
    """The scan finds the token after an unmatched character by searching on (sdl.lexer's
    ``tokens``): right only while no terminal looks behind its start."""
    from sdl import lexer as lx
    for t in lx.file_lexer().terminals:
        regexp = t.pattern.to_regexp()
        assert "(?<" not in regexp and not regexp.startswith(("\\b", "\\B", "^")), t.name


def test_a_string_may_span_lines_and_the_tokens_after_it_keep_their_lines():
    """POV-Ray 3.7 reads a newline inside a string as part of it (shapes3.inc's warnings span lines)."""
    toks = lex_text('#warning concat("a\n b") \nsphere', "t.pov")
    strings = [t for t in toks if t.type == "STRING"]
    assert [s.data for s in strings] == ["a\n b"]
    assert (toks[-1].type, toks[-1].line, toks[-1].column) == ("SPHERE", 3, 1)


def test_a_backslash_ending_a_line_inside_a_string_is_an_error():
    with pytest.raises(SceneError) as e:
        lex_text('#debug "a\\\n b"', "t.pov")
    assert str(e.value) == "t.pov:1:8: unterminated string"
