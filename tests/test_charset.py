"""Non-ASCII strings under ``global_settings { charset }`` (sdl/charset.py), compared line by line
with POV-Ray 3.7's #debug output and the files its #write writes."""
import pytest

from debug_output import povc_lines, povray_lines, write_scene
from sdl import SceneError, load_scene, parse_text
from sdl.charset import as_text

STRINGS = '''#declare S = "aé€b";
#declare U = "\\u00e9x";
#debug concat("|", S, "|", str(strlen(S), 0, 0), "|", str(asc(substr(S, 2, 1)), 0, 0), "\\n")
#debug concat("|", U, "|", str(strlen(U), 0, 0), "|", str(asc(U), 0, 0), "\\n")
#debug concat("|", chr(233), "|", str(asc(chr(8364)), 0, 0), "|", strupr("é"), "|\\n")
#debug "|é|\\n"
#fopen F "out.txt" write
#write (F, S, ",", U, "\\n")
#fclose F
#fopen F "in.txt" read
#read (F, R)
#debug concat("|", R, "|", str(strlen(R), 0, 0), "\\n")
'''


@pytest.mark.parametrize("head", [
    "",                                            # the default: ascii
    "global_settings { charset ascii }\n",
    "global_settings { charset utf8 }\n",
    "\ufeff",                                      # a UTF-8 byte order mark: POV-Ray switches to utf8
    "#version 3.1;\n",                             # before 3.5 ascii keeps each byte (Latin-1)
    "global_settings { charset ascii }\n#declare T = \"é\";\n#debug concat(\"|\", str(strlen(T), 0, 0), \"\\n\")\n"
    "global_settings { charset utf8 }\n",           # the charset read so far, literal by literal
])
def test_strings_match_povray_line_by_line(povray, tmp_path, head):
    (tmp_path / "in.txt").write_text('"é€", 1\n', encoding="utf-8")
    scene = write_scene(tmp_path, "s.pov", head + STRINGS)
    expected = povray_lines(povray, scene)
    written = (tmp_path / "out.txt").read_bytes()
    assert len(expected) >= 5
    (tmp_path / "out.txt").unlink()
    # before 3.5 POV-Ray writes the low byte of each character: chr(233) is the byte 0xE9 alone,
    # not UTF-8 text; both sides show U+FFFD there (povray_lines reads POV-Ray's output so)
    assert povc_lines(scene) == expected
    assert (tmp_path / "out.txt").read_bytes() == written


def test_charset_sys_refuses_every_string_as_povray_on_unix(tmp_path):
    """POV-Ray's Unix build has no system conversion: the first string that is not empty stops it."""
    scene = write_scene(tmp_path, "s.pov", 'global_settings { charset sys }\n#declare E = "";\n#debug "abc"\n')
    with pytest.raises(SceneError) as e:
        load_scene(scene)
    assert str(e.value).startswith(f"{scene}:3:8: Cannot convert system specific text format to Unicode")


def glyphs(text):
    (node,) = parse_text(text).objects
    return [item.outline.index for item in node.items]


def test_text_objects_take_the_characters_the_charset_made():
    ascii_glyphs = glyphs('text { ttf "timrom.ttf" "Aé" 1, 0 }')                    # A and two spaces
    utf8_glyphs = glyphs('global_settings { charset utf8 }\ntext { ttf "timrom.ttf" "Aé" 1, 0 }')
    escaped = glyphs('text { ttf "timrom.ttf" "A\\u00e9" 1, 0 }')                     # 233 in any charset
    assert len(ascii_glyphs) == 1 and len(utf8_glyphs) == 2 and len(escaped) == 2
    assert ascii_glyphs[0] == utf8_glyphs[0]


def test_written_text_makes_characters_above_127_spaces():
    assert as_text("a\u00e9\u20acb", 3.7) == "a  b"
    assert as_text("a\u00c3\u00a9", 3.1) == "a\u00e9"          # the bytes C3 A9, UTF-8 for é
