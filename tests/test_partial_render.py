"""Partial renders (+SC +EC +SR +ER, Start_Column= ...): povc and POV-Ray 3.7 run with the same
switches in two folders, their files compared (names, size, channels, pixels), and the area
POV-Ray draws for each kind of value (compare/render_area.py).
"""
import numpy as np
import pytest

from compare.options import OptionsError, parse
from compare.render_area import RenderArea, RenderAreaError, render_area
from test_cli_povray_style import _povc, _read, assert_same_output, run_both  # noqa: F401 (fixture)


@pytest.mark.parametrize("args", [
    ["+SC10", "+EC40", "+SR5", "+ER20"],                  # pixels, counted from 1
    ["+SR0.25", "+ER0.5"],                                # fractions
    ["+SC0.5", "+SR0.3"],                                 # a start alone: to the far edge
    ["+SC1.5", "+EC3.7", "+SR0.999"],                     # fractions of pixels dropped
    ["+A0.3", "+SC13", "+EC70", "+SR0.3", "+ER0.77"],     # method 1's blocks start at the area
    ["+A0.1", "+AM2", "+R3", "+SC0.2", "+EC0.9", "+SR7", "+ER50"],
    ["Start_Column=0.1", "End_Column=0.6", "Start_Row=3", "End_Row=1.0"],
    ["+SC11", "+EC10"],                                   # ends before it starts: all black
])
def test_partial_render_files_match_povray(run_both, args):
    """The whole image is written, black outside the area, as POV-Ray writes it."""
    ref, ours = run_both(["+W80", "+H60", "-D", "scene.pov", *args])
    assert_same_output(ref, ours)
    _, _, pixels = _read(ours.folder / ours.written[0])
    assert pixels.shape == (60, 80, 3)
    area = parse(["+W80", "+H60", *args]).render_area()
    outside = np.ones((60, 80), bool)
    outside[area.top:area.bottom, area.left:area.right] = False
    assert outside.any() and not pixels[outside].any()
    assert area.empty or pixels[~outside].any()


@pytest.mark.parametrize("args, message", [
    (["+SC-5"], "Invalid start column or row"),
    (["+SR100"], "Invalid start column or row"),
    (["+EC81"], "Invalid end column or row"),
    (["+ER0"], "Invalid end column or row"),
    (["+SC43", "+EC10"], "Out of memory"),
    (["+SRabc"], "+SR needs a number"),
])
def test_bad_areas_fail_as_in_povray(run_both, args, message):
    """Exit status 1 in both, no file written; povc says POV-Ray's reason in one line."""
    ref, ours = run_both(["+W80", "+H60", "-D", "scene.pov", *args])
    assert ref.code == ours.code == 1, (ref.log[-500:], ours.log)
    # POV-Ray leaves its render state file (for +C, which povc refuses) and no image
    assert [name for name in ref.written if not name.endswith(".pov-state")] == []
    assert ours.written == []
    assert message in ours.log and ours.log.strip().count("\n") == 0


# Areas POV-Ray 3.7.0.10 drew at +W80 +H60 (its "Rendered N of N pixels" and the file's
# non-black pixels over a background, 2026-12-21): (values, (top, bottom, left, right)).
MEASURED = [
    (dict(start_column=10, end_column=40, start_row=5, end_row=20), (4, 20, 9, 40)),
    (dict(start_column=0, end_column=0.1), (0, 60, 0, 8)),
    (dict(start_column=1.5, end_column=3.7), (0, 60, 0, 3)),
    (dict(start_row=0.999), (59, 60, 0, 80)),
    (dict(start_column=80), (0, 60, 79, 80)),
    (dict(end_row=1.0001), (0, 1, 0, 80)),
    (dict(start_row=1, end_row=1), (0, 60, 0, 80)),
    (dict(start_column=0.5, end_column=0.5), (0, 60, 40, 40)),
    (dict(start_column=42, end_column=10), (0, 60, 41, 41)),
    (dict(start_row=12, end_row=10, start_column=12, end_column=10), (11, 11, 11, 11)),
    (dict(start_row=50, end_row=60, start_column=30, end_column=10), (49, 60, 29, 29)),
]


@pytest.mark.parametrize("values, expected", MEASURED)
def test_areas_povray_drew(values, expected):
    assert render_area(80, 60, **values).as_tuple() == expected


def test_values_are_single_precision_as_in_povray():
    """POV-Ray keeps the values as 32-bit floats: 0.3 is a little over 0.3."""
    assert render_area(80, 60, start_row=0.3) == RenderArea(18, 60, 0, 80)


@pytest.mark.parametrize("values, message", [
    (dict(start_column=-0.5), "Invalid start column"), (dict(end_column=200), "Invalid end"),
    (dict(start_row=43, end_row=10), "Out of memory"),
    (dict(start_row=50, end_row=60, start_column=50, end_column=10), "Out of memory"),
    # POV-Ray 3.7.0.10 dies of a floating point exception (exit status 136) here
    (dict(start_row=11, end_row=10, start_column=11, end_column=10), "divides by zero"),
])
def test_areas_povray_refuses(values, message):
    with pytest.raises(RenderAreaError, match=message):
        render_area(80, 60, **values)


def test_the_area_is_checked_at_the_final_size():
    """A later +W decides: +SC70 is refused at 64 columns, not at 80."""
    assert parse(["+W80", "+SC70", "+H60"]).render_area().left == 69
    with pytest.raises(OptionsError, match="Invalid start column"):
        parse(["+W80", "+SC70", "+W64"])


def test_a_partial_render_with_radiosity_is_refused(tmp_path):
    """POV-Ray's radiosity pretrace samples only the area's blocks: refused by name, exit 1,
    nothing written."""
    (tmp_path / "rad.pov").write_text(
        "#version 3.7; global_settings { radiosity { count 20 } }\n"
        "camera { location -4*z look_at 0 } light_source { <3, 5, -4> rgb 1 }\n"
        "sphere { 0, 1 pigment { rgb 0.8 } }\n")
    code, _, err = _povc(tmp_path, "rad.pov", "+W16", "+H12", "+SC0.5", "+Orad.png")
    assert code == 1 and not (tmp_path / "rad.png").exists()
    assert err.strip().splitlines()[-1] == ("povc: a partial render (+SC +EC +SR +ER) of a scene with "
                                   "radiosity is not implemented")
