"""substr() and datetime() at their edges, as POV-Ray 3.7 computes them: a substring of length 0
from anywhere (position 0 and one past the end too), datetime of negative and fractional days and
at the first and last seconds of boost's calendar (1400..9999), odd formats; POV-Ray's own errors
("Illegal parameters in substr.", "Year is out of valid range: 1400..9999", a result too long for
strftime's buffer) where POV-Ray stops, and a refusal that says so where POV-Ray's result is
undefined (substr from position 0, a time whose seconds overflow time_t, NaN)."""

import pytest

from debug_output import povc_lines, povray_lines, povray_log, write_scene
from sdl import SceneError, parse_text

DEFINED = r'''#version 3.7;
#macro P(S) #debug concat("|[", S, "]\n") #end
P(substr("abc", 1, 0)) P(substr("abc", 0, 0)) P(substr("abc", 4, 0)) P(substr("", 1, 0))
P(substr("abc", 3, 1)) P(substr("abc", 2.7, 1.9)) P(substr("abc", 1, 3))
P(datetime(0)) P(datetime(-1)) P(datetime(-0.5, "%H:%M:%S")) P(datetime(-1.5, "%j %a %U"))
P(datetime(-219145)) P(datetime(2921939.99999)) P(datetime(0.5, "%Y")) P(datetime(0, "%Q"))
P(datetime(0, "%%")) P(datetime(0, "%")) P(datetime(0, "abc%")) P(datetime(0, "%c")) P(datetime(0, "%s"))
P(datetime(0, "%c%c"))
'''


def test_defined_edges_match_povray_line_by_line(povray, tmp_path):
    scene = write_scene(tmp_path, "defined.pov", DEFINED)
    expected = povray_lines(povray, scene)
    assert len(expected) == 21 and expected[11] == "|[1400-01-01 00:00:00Z]"
    assert povc_lines(scene) == expected


# (expression, message start, whether POV-Ray stops there too: checked in POV-Ray for a few)
REFUSED = [
    ('substr("abc", 2, 5)', "Illegal parameters in substr.", True),
    ('substr("abc", 1, -1)', "Illegal parameters in substr.", False),
    ('substr("abc", -1, 2)', "Illegal parameters in substr.", False),
    ('datetime(-219150)', "Year is out of valid range: 1400..9999", True),
    ('datetime(2921940)', "Year is out of valid range: 1400..9999", False),
    ('datetime(1e12)', "Year is out of valid range: 1400..9999", False),
    ('datetime(0, "%c%c%c%c%c%c%c%c%c")', "Invalid formatting code in format string, or resulting string too long.",
     True),
    ('substr("abc", 0, 2)', "substr() from position 0 for 2: POV-Ray copies from before the string", False),
    ('datetime(1e15)', "datetime() of 1e+15 days: its seconds do not fit POV-Ray's 64-bit time_t", False),
    ('datetime(val("nan"))', "datetime() of nan days", False),
]


@pytest.mark.parametrize("expression, message, povray_stops", REFUSED, ids=[r[0] for r in REFUSED])
def test_refused_at_its_place(povray, tmp_path, expression, message, povray_stops):
    text = f'#version 3.7;\n#declare S = {expression};\n'
    if povray_stops:
        scene = write_scene(tmp_path, "refused.pov", text)
        log = povray_log(povray, scene)
        assert "line 2: Parse Error: " + message[:30] in log
    with pytest.raises(SceneError) as e:
        parse_text(text, "t.pov")
    assert e.value.line == 2 and e.value.message.startswith(message), e.value
