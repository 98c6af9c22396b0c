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


def test_keyword_lookup_lexes_as_larks_own_lexer():
    """The dict lookup that retypes keywords gives Lark's tokens exactly (on POV-Ray's includes)."""
    import copy
    import glob

    from lark.lexer import BasicLexer, LexerThread

    from sdl import lexer as lx

    larks_own = BasicLexer(copy.copy(lx.token_parser().lexer_conf))
    files = sorted(glob.glob("/usr/share/povray-3.7/include/*.inc"))[:12]
    assert files, "POV-Ray's include files are needed (make povray)"
    kinds = set()
    for f in files:
        text = open(f, errors="replace").read()
        want = [(t.type, str(t)) for t in LexerThread.from_text(larks_own, text).lex(None)]
        got = [(t.type, str(t)) for t in lx.file_lexer().lex(text)]
        assert got == want, f
        kinds |= {t for t, _ in got}
    assert {"IDENTIFIER", "BOX", "CYLINDER", "PIGMENT", "FINISH", "MERGE"} <= kinds
