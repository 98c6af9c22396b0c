"""Animation: the frames and clock values POV-Ray's options give, the frame files' names,
and scene 76 rendered as ten frames, each matched against POV-Ray's."""
from __future__ import annotations

import json
import math
import re
import subprocess
import sys
from pathlib import Path

import pytest

from compare import cli
from compare import options as pov_options
from compare.animation import chosen_frames, notes, numbered, plan
from sdl.clock import SceneClock
from sdl.loader import parse_declarations

ROOT = Path(__file__).resolve().parent.parent
SCENE = ROOT / "scenes" / "76_animation.pov"


def frames_of(*argv):
    """(number, clock, clock_delta, final_frame) of each frame ``argv`` renders."""
    p = plan(pov_options.parse(list(argv)).animation)
    return [(f.number, f.clock.clock, f.clock.clock_delta, f.clock.final_frame) for f in p.frames]


# What POV-Ray 3.7.0.10 printed (#debug of str(clock, 0, 9) etc.) for each command line,
# run by hand with `povray t.pov +W8 +H6 ARGS`: frame numbers, and clock, clock_delta and
# final_frame of the first frame.
POVRAY_FRAMES = [
    (("+KFF10",), list(range(1, 11)), (0.0, 0.111111, 10.0)),
    (("+KFF4", "+KC"), [1, 2, 3, 4], (0.0, 0.25, 5.0)),          # cyclic: one frame short
    (("+KFF10", "+SF0.5", "+EF0.7"), [5, 6, 7], (0.444444448, 0.111111, 10.0)),
    (("+KFF3", "+KC", "+SF2"), [2, 3], (0.333333343, 0.333333, 4.0)),
    (("+KFF12", "+SF0.99", "+EF0.2"), [11], (0.909090936, 0.0909091, 12.0)),  # end < start
    (("+KFF7", "+STP3"), [1, 4, 7], (0.0, 0.166667, 7.0)),
    (("+KFF7", "+STP3", "+EF6"), [1, 4], (0.0, 0.166667, 7.0)),
    (("+KFI0", "+KFF4", "+KI2", "+KF3"), [0, 1, 2, 3, 4], (2.0, 0.25, 4.0)),
    (("+KFI-3", "+KFF2"), [0, 1, 2], (0.0, 0.5, 2.0)),               # initial frame >= 0
    (("+KFF5", "+STP0"), [1, 2, 3, 4, 5], (0.0, 0.25, 5.0)),         # step >= 1
    (("+KFF3", "+KI1", "+KF1"), [1, 2, 3], (1.0, 0.0, 3.0)),
    (("Final_Frame=3", "Subset_Start_Frame=0.5", "Cyclic_Animation=on", "Frame_Step=2"),
     [2], (0.333333343, 0.333333, 4.0)),
]


@pytest.mark.parametrize("argv, numbers, first", POVRAY_FRAMES)
def test_frames_and_clocks_are_povrays(argv, numbers, first):
    """Each option set renders POV-Ray's frames, the first at POV-Ray's clock values."""
    frames = frames_of(*argv)
    assert [f[0] for f in frames] == numbers
    assert frames[0][1:] == pytest.approx(first, abs=1e-9)


def test_clock_is_single_precision_and_declared_values_have_six_digits():
    """clock is POV-Ray's float (0.111111112 for frame 2 of 10); clock_delta went through
    a stream (0.111111)."""
    frame = plan(pov_options.parse(["+KFF10"]).animation).frames[1]
    assert frame.clock.clock == 0.1111111119389534
    assert frame.clock.clock_delta == 0.111111
    assert frame.clock.clock_on == 1.0 and frame.clock.frame_number == 2.0


@pytest.mark.parametrize("argv", [(), ("+KFF0",), ("+KFI1", "+KFF1"), ("+KFI0",), ("+KC",),
                                  ("Initial_Frame=1", "Final_Frame=1")])
def test_still_images(argv):
    """No frames, +KFF0 and frames 1 to 1 are a still image: every value 0, no number."""
    p = plan(pov_options.parse(list(argv)).animation)
    assert not p.is_animation and len(p.frames) == 1 and p.frames[0].number is None
    assert p.frames[0].clock == SceneClock()


def test_still_clock_switch():
    """+K sets a still image's clock and clock_on, as POV-Ray's Clock= does."""
    clock = plan(pov_options.parse(["+K0.3"]).animation).frames[0].clock
    assert clock.clock == pytest.approx(0.3, abs=1e-7) and clock.clock_on == 1.0
    assert clock.clock_delta == 0.0


@pytest.mark.parametrize("argv, number", [(("+KFI5", "+KFF2"), 5), (("+KFI2", "+KFF2"), 2),
                                          (("+KFI1",), 1), (("+KFF1",), 1)])
def test_one_frame_animations_have_povrays_nan_clock(argv, number):
    """A final frame not after the initial one is one frame with an infinite clock_delta and
    a NaN clock, as POV-Ray prints them (file t5.png for +KFI5 +KFF2)."""
    p = plan(pov_options.parse(list(argv)).animation)
    assert [f.number for f in p.frames] == [number] and p.digits == 1
    assert math.isnan(p.frames[0].clock.clock) and p.frames[0].clock.clock_delta == math.inf
    assert "its clock is NaN" in notes(pov_options.parse(list(argv)).animation)[0]


@pytest.mark.parametrize("argv, message", [
    (["+KFFx"], "+KFF needs a whole number, got 'x'"),
    (["+SF"], "+SF needs a number"),
    (["Initial_Clock=abc"], "Initial_Clock needs a number"),
    (["Cyclic_Animation=maybe"], "Cyclic_Animation needs on or off"),
    (["+KLA"], "clockless animation"),
    (["Clockless_Animation=on"], "clockless animation"),
    (["+UF"], "field rendering is not implemented"),
    (["Field_Render=on"], "field rendering is not implemented"),
    (["+KC5"], "+KC takes no value"),
])
def test_bad_animation_options(argv, message):
    with pytest.raises(pov_options.OptionsError, match=re.escape(message)):
        pov_options.parse(argv)


def test_field_rendering_and_clockless_animation_off_are_povcs_way():
    """Turned off (as benchmark.ini writes them) they change nothing; on, they are refused."""
    pov_options.parse(["Field_Render=off", "Odd_Field=off", "Clockless_Animation=off", "-UF",
                       "-KLA"])


def test_test_abort_count_changes_nothing():
    """Test_Abort_Count (four distribution animations' .ini set it) only counts with Test_Abort
    on, which stays refused."""
    assert "the image is the same" in pov_options.parse(["Test_Abort_Count=100"]).notes[0]
    with pytest.raises(pov_options.OptionsError, match="Test_Abort: test-abort"):
        pov_options.parse(["Test_Abort=on"])


def test_switch_values_read_as_povray_reads_them():
    """sscanf: +KFF2.5 is frame 2; -KFF10 is +KFF10; -KC turns an earlier +KC off."""
    assert [f[0] for f in frames_of("+KFF2.5")] == [1, 2]
    assert [f[0] for f in frames_of("-KFF3")] == [1, 2, 3]
    assert [f[0] for f in frames_of("+KFF3", "+KC", "-KC")] == [1, 2, 3]


@pytest.mark.parametrize("name, number, digits, expected", [
    ("t.png", 1, 2, "t01.png"), ("t.png", 10, 2, "t10.png"), ("a/foo.png", 3, 1, "a/foo3.png"),
    ("foo.x.png.tga", 2, 1, "foo.x.png2.tga"), ("t.png", None, 0, "t.png"),
    ("t.png", 100, 2, "100.png"),    # a subset past the final frame: digits written over the name
])
def test_frame_file_names(name, number, digits, expected):
    ext = ".tga" if name.endswith(".tga") else ".png"
    assert numbered(Path(name), ext, number, digits) == Path(expected)


def test_chosen_frames():
    p = plan(pov_options.parse(["+KFF10"]).animation)
    assert [f.number for f in chosen_frames(p, None)] == list(range(1, 11))
    assert [f.number for f in chosen_frames(p, "1,5,10")] == [1, 5, 10]
    assert [f.number for f in chosen_frames(p, None, spread=3)] == [1, 6, 10]
    with pytest.raises(ValueError, match="frame 11 is not rendered"):
        chosen_frames(p, "11")
    with pytest.raises(ValueError, match="not a frame number"):
        chosen_frames(p, "1,x")
    with pytest.raises(ValueError, match="needs an animation"):
        chosen_frames(plan(pov_options.parse([]).animation), "1")


def test_the_parse_sees_the_frames_clock():
    """Every name, in expressions and in functions, has the frame's value."""
    clock = SceneClock(clock=0.25, clock_on=1.0, clock_delta=0.5, frame_number=3.0,
                       initial_frame=1.0, final_frame=5.0, initial_clock=-1.0, final_clock=1.0)
    d = parse_declarations("""
        #declare A = array[8] { clock, clock_on, clock_delta, frame_number, initial_frame,
                                final_frame, initial_clock, final_clock }
        #declare F = function { clock * 4 + x }
        #declare B = F(1, 0, 0);
        #if (frame_number = 3) #declare C = 1; #else #declare C = 0; #end""", clock=clock)
    assert [d["A"].get(i) for i in range(8)] == [0.25, 1, 0.5, 3, 1, 5, -1, 1]
    assert d["B"] == 2.0 and d["C"] == 1.0


# ---- against POV-Ray ---------------------------------------------------------------------

_VALUES_SCENE = """#debug concat("F ", str(frame_number, 0, 6), " ", str(clock, 0, 9), " ",
  str(clock_delta, 0, 9), " ", str(clock_on, 0, 0), " ", str(initial_frame, 0, 0), " ",
  str(final_frame, 0, 0), " ", str(initial_clock, 0, 6), " ", str(final_clock, 0, 6), "\\n")
camera { location -3 * z look_at 0 }
"""


@pytest.mark.parametrize("argv", [("+KFF4", "+KC", "+KI-1", "+KF2"), ("+KFI3", "+KFF9", "+SF0.5",
                                                                       "+STP2"), ("+K0.7",)])
def test_clock_values_printed_by_povray(povray, tmp_path, capfd, argv):
    """The eight values each frame's parse sees, printed by POV-Ray and by povc (#debug)."""
    import sdl

    scene = tmp_path / "t.pov"
    scene.write_text(_VALUES_SCENE)
    proc = subprocess.run([povray.exe, str(scene), "+W8", "+H6", "-D", "-P", "-GR", "-GS",
                           *argv], cwd=tmp_path, capture_output=True, text=True, timeout=120)
    theirs = [line for line in (proc.stdout + proc.stderr).splitlines() if line.startswith("F ")]
    capfd.readouterr()
    for frame in plan(pov_options.parse(list(argv)).animation).frames:
        sdl.load_scene(scene, clock=frame.clock)
    printed = capfd.readouterr()
    ours = [line for line in (printed.out + printed.err).splitlines() if line.startswith("F ")]
    assert theirs and ours == theirs


_ANIMATION_INI = """Initial_Frame=0
Final_Frame=4
Cyclic_Animation=on
Subset_Start_Frame=0.4
Output_File_Name=movie
"""


@pytest.mark.parametrize("argv, expected", [
    (["+W8", "+H6", "+KFF10", "+SF0.3", "+FN"], [f"t{n:02d}.png" for n in range(3, 11)]),
    (["+W8", "+H6", "anim.ini"], ["movie2.png", "movie3.png", "movie4.png"]),
    (["+W8", "+H6", "+KFF3", "+Omovie.tga", "+FT"], ["movie1.tga", "movie2.tga", "movie3.tga"]),
])
def test_frame_files_named_as_povray_names_them(povray, tmp_path, argv, expected):
    """povc and POV-Ray write the same frame files for an animation's options, switches or an
    INI file (+KFF10 +SF0.3: t03 ... t10)."""
    files = {"t.pov": "camera { location -3 * z look_at 0 } sphere { 0, 1 pigment { rgb clock } }"
                      "\nlight_source { -9 * z, 1 }\n", "anim.ini": _ANIMATION_INI}
    written = {}
    for who in ("povray", "povc"):
        folder = tmp_path / who
        folder.mkdir()
        for name, text in files.items():
            (folder / name).write_text(text)
        if who == "povray":
            subprocess.run([povray.exe, "t.pov", "-D", "-P", "-GR", "-GS", *argv], cwd=folder,
                           capture_output=True, timeout=120, check=True)
        else:
            assert subprocess.run([sys.executable, "-m", "compare.cli", "t.pov", *argv],
                                  cwd=folder, capture_output=True, timeout=300,
                                  env=_env()).returncode == 0
        written[who] = sorted(set(p.name for p in folder.iterdir()) - set(files))
    assert written["povray"] == expected
    assert written["povc"] == written["povray"]


def _env():
    import os
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT), env.get("PYTHONPATH")]))
    return env


def test_scene_76_every_frame_matches_povray(povray, tmp_path, capsys):
    """Scene 76 as ten frames at 160x120: every frame >= 99.5% within 2/255 of POV-Ray's, and
    the frames differ from each other (the clock moves the picture)."""
    from compare.images import read_image

    out = tmp_path / "cmp"
    code = cli.main(["compare", str(SCENE), "+W160", "+H120", "+KFF10", "--out", str(out)])
    record = json.loads((out / "metrics.json").read_text())
    pct = {f["frame"]: f["metrics"]["pct_within_2_255"] for f in record["frames"]}
    assert sorted(pct) == list(range(1, 11))
    assert all(p >= 99.5 for p in pct.values()), pct
    assert code in (0, 1)
    first, last = read_image(out / "povray01.png"), read_image(out / "povray10.png")
    middle = read_image(out / "povray06.png")
    assert (first != middle).any() and (middle != last).any()
    assert record["worst_frame"] == min(pct, key=lambda n: (pct[n], -n)) or \
        pct[record["worst_frame"]] == min(pct.values())


def test_an_ini_line_of_switches_may_hold_options(tmp_path):
    """POV-Ray reads ``+kff20 +kc declare=fp=0`` on one line (splinefollow.ini); the suite
    keeps an animation .ini's frame settings and declares, not its size or antialiasing."""
    from compare.discover import animation_settings, is_animation
    from compare.ini import parse_ini

    entries = parse_ini("+kf0.5 +kff20 +kc declare=fp=0\n", "x.ini")
    assert [(e.kind, e.key, e.value) for e in entries] == [
        ("switch", "+kf0.5", None), ("switch", "+kff20", None), ("switch", "+kc", None),
        ("option", "declare", "fp=0")]
    (tmp_path / "s.pov").write_text("")
    (tmp_path / "s.ini").write_text("Antialias=On\n+w200 +h100\n+kf0.5 +kff20 +kc declare=fp=0\n"
                                    "Subset_Start_Frame=2\nPause_when_Done=off\n")
    assert animation_settings(tmp_path / "s.ini") == ["+kf0.5", "+kff20", "+kc", "declare=fp=0",
                                                      "Subset_Start_Frame=2"]
    assert is_animation(tmp_path / "s.pov")
