"""A pigment body or colour map entry whose colour POV-Ray refuses by its first token is refused
with POV-Ray's message (``sdl/colour_starts.py``), and what it accepts still is; before 3.5 colour
values one after another without commas are each a colour.  Each case is checked against POV-Ray
3.7's own parse in the test run."""
import re

import pytest

from debug_output import povc_lines, povray_lines, povray_log, write_scene
from sdl import SceneError, parse_text

HEAD = ('#version 3.7;\n#include "colors.inc"\n#declare F = 0.5; #declare V = <1, 0, 0>;\n'
        '#declare Fn = function { x } #declare Pf = function { pigment { rgb 1 } }\n'
        '#declare C5 = <1, 0, 0, 0, 0>; #declare C4 = <1, 0, 0, 0>; #declare C2 = <1, 0>;\n'
        '#declare A = array[2] {rgb 1, <1, 0, 0, 0, 0>}\n')      # a vector of five terms is a colour

PIGMENTS_REFUSED = [
    "0.5*Red filter 1", "0.5", "F*Red", "V", "sin(1)*Red", "x", "pi", "-Red", "+Red", "(Red) filter 1",
    "<1, 0, 0>", "uv_mapping 0.5*Red", "Fn", "Pf", "C4", "C2",
]
PIGMENTS_ACCEPTED = ["Red*0.5 filter 1", "color 0.5*Red filter 1", "rgb 1", "filter 1", "Red + Blue", "C5",
                     "A[1]"]

MAPS_REFUSED = [
    "[0 V] [1 Blue]", "[0 x] [1 Blue]", "[0 F] [1 Blue]", "[0 Red Blue]", "[0 1 color Red rgb 1]",
    "[0 0.5*<1, 0, 0>] [1 Blue]", "[0 0.5*Red transmit 1] [1 Blue]", "[0 0.5 Blue]", "[0 0.5 0.6]",
    "[0 1 Red Blue]", "[0 <1, 0, 0>] [1 Blue]", "[0 C4] [1 A[0]]", "[0 C2] [1 A[0]]",
]
MAPS_ACCEPTED = [
    "[0 1 rgb 0 color Red]", "[0 F*Red] [1 Blue]", "[0 sin(1)*Red] [1 Blue]", "[0 rgb 1 red 0]",
    "[0 (Red)] [1 Blue]", "[0, 0.5*Red] [1 Blue]", "[0 Red filter 0.5] [1 Blue]", "[0 C5] [1 A[1]]",
    "[0 C5 filter 1] [1 A[0]]",
]


def _pigment_scene(body):
    return HEAD + f"sphere {{ 0, 1 pigment {{ {body} }} }}\n"


def _map_scene(entries):
    return HEAD + f"sphere {{ 0, 1 pigment {{ gradient x color_map {{ {entries} }} }} }}\n"


def _povray_error(povray, tmp_path, text):
    """POV-Ray's parse error message for ``text`` (its console's line breaks joined), or None."""
    log = povray_log(povray, write_scene(tmp_path, "colour.pov", text))
    found = re.search(r"line (\d+): Parse Error: (.*?)\nFatal error", log, re.S)
    if found is None:
        return None
    return int(found.group(1)), re.sub(r"\s*\n\s*", " ", found.group(2)).strip()


@pytest.mark.povray
@pytest.mark.parametrize("text", [_pigment_scene(b) for b in PIGMENTS_REFUSED]
                         + [_map_scene(m) for m in MAPS_REFUSED],
                         ids=[f"pigment {b}" for b in PIGMENTS_REFUSED] + [f"map {m}" for m in MAPS_REFUSED])
def test_a_colour_povray_refuses_by_its_first_token_is_refused_with_its_message(povray, tmp_path, text):
    expected = _povray_error(povray, tmp_path, text)
    assert expected is not None, "POV-Ray accepted it"
    with pytest.raises(SceneError) as e:
        parse_text(text, "t.pov")
    assert (e.value.line, e.value.message) == expected


@pytest.mark.povray
@pytest.mark.parametrize("text", [_pigment_scene(b) for b in PIGMENTS_ACCEPTED]
                         + [_map_scene(m) for m in MAPS_ACCEPTED],
                         ids=[f"pigment {b}" for b in PIGMENTS_ACCEPTED] + [f"map {m}" for m in MAPS_ACCEPTED])
def test_a_colour_povray_accepts_is_accepted(povray, tmp_path, text):
    assert _povray_error(povray, tmp_path, text) is None
    parse_text(text, "t.pov")


def test_a_colour_map_entry_starting_with_a_float_is_the_five_term_colour():
    scene = parse_text(_map_scene("[0 0.5*Red] [1 F*Blue]"))
    colour_map = scene.objects[0].texture.pigment.color_map
    assert colour_map.colors.tolist() == [[0.5, 0, 0, 0, 0], [0, 0, 0.5, 0, 0]]


OLD_VALUES = r'''#version 3.7;
#include "colors.inc"
#macro P(N, C) #debug concat("|", N, " ", vstr(5, C, ",", 0, 4), "\n") #end
#version 3.1;
#macro M(X, Y) P("arg", X) P("arg", Y) #end
M(Red*0.5 filter 1 Blue transmit 0.5)
M(Red*0.5 filter 1, Blue transmit 0.5)
M(Red Blue)
M(Red - Blue, Green)
M(<1, 0, 0> Blue filter 1)
#declare Arr = array[2] {Red*0.5 filter 1 Green*2 transmit 1}
P("element", Arr[0]) P("element", Arr[1])
#version 3.7;
'''


@pytest.mark.povray
def test_old_colour_values_without_commas_are_each_a_colour_as_povray(povray, tmp_path):
    scene = write_scene(tmp_path, "old_values.pov", OLD_VALUES)
    extra = [f"+L{povray.include_dir}"] if povray.include_dir else []
    expected = povray_lines(povray, scene, *extra)
    assert len(expected) == 12
    assert expected[1] == "|arg 0.0000,0.0000,1.0000,0.0000,0.5000"     # Blue's own transmit
    assert povc_lines(scene) == expected


def test_a_pigment_of_the_same_tokens_but_a_smaller_vector_is_still_refused():
    """Parse shapes are cached by token types; a declared vector's size decides this verdict."""
    text = ("#declare C5 = <1, 0, 0, 0, 0>; #declare C4 = <1, 0, 0, 0>;\n"
            "sphere { 0, 1 pigment { C5 } }\nsphere { 0, 1 pigment { C4 } }\n")
    with pytest.raises(SceneError) as e:
        parse_text(text, "t.pov")
    assert (e.value.line, e.value.message) == (3, "No matching } in 'pigment', 4d-vector identifier found instead")
