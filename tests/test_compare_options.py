"""POV-Ray command-line switches."""
import pytest

from compare.options import (DEFAULT_AA_THRESHOLD, OptionsError, RenderOptions, parse,
                             split_args)


def test_defaults_are_povrays():
    o = parse([])
    assert (o.width, o.height) == (320, 240)
    assert o.output is None and o.input is None
    assert o.library_paths == () and o.antialias is None and not o.display


def test_size_output_input_and_libraries():
    o = parse(["+W640", "+H480", "+Oout/a.png", "+Iscene.pov", "+Linc", "+L/usr/x"])
    assert (o.width, o.height) == (640, 480)
    assert o.output == "out/a.png" and o.input == "scene.pov"
    assert o.library_paths == ("inc", "/usr/x")


def test_switch_letters_are_case_insensitive():
    o = parse(["+w64", "+h48", "+lfoo"])
    assert (o.width, o.height, o.library_paths) == (64, 48, ("foo",))


@pytest.mark.parametrize("args, expected", [
    (["+A"], DEFAULT_AA_THRESHOLD),
    (["+A0.1"], 0.1),
    (["-A"], None),
    (["-A0.1"], None),
    (["+A", "-A"], None),
    (["-A", "+A0.05"], 0.05),
])
def test_antialiasing(args, expected):
    assert parse(args).antialias == expected


def test_display():
    assert parse(["+D"]).display and not parse(["+D", "-D"]).display


def test_pass_through_switches_are_kept_verbatim():
    assert parse(["+Q9", "+R3", "-J"]).extra == ("+Q9", "+R3", "-J")


def test_unknown_switches_are_all_named():
    with pytest.raises(OptionsError) as e:
        parse(["+W10", "+Yfoo", "+Z", "-N"])
    message = str(e.value)
    assert "+Yfoo" in message and "+Z" in message and "-N" in message
    assert "+W10" not in message


def test_non_switch_token_is_unknown():
    with pytest.raises(OptionsError, match="Quality_Level=3"):
        parse(["Quality_Level=3"])


@pytest.mark.parametrize("bad", ["+W", "+W0", "+Wabc", "+H-3", "+Afoo", "+O", "+L"])
def test_malformed_values(bad):
    with pytest.raises(OptionsError):
        parse([bad])


def test_defaults_argument():
    base = RenderOptions(width=10, height=20, library_paths=("a",))
    o = parse(["+Lb"], defaults=base)
    assert (o.width, o.height, o.library_paths) == (10, 20, ("a", "b"))


def test_split_args_keeps_lowercase_dash_options_for_argparse():
    pov, rest = split_args(["render", "s.pov", "-o", "x.png", "+W8", "-A", "--out", "d", "-D"])
    assert pov == ["+W8", "-A", "-D"]
    assert rest == ["render", "s.pov", "-o", "x.png", "--out", "d"]
    assert split_args(["-d", "+fN", "-h"]) == (["-d", "+fN"], ["-h"])


def test_povray_args_round_trip():
    o = parse(["+W64", "+H48", "+Linc", "+A0.2", "+Q9"])
    assert o.povray_args() == ["+W64", "+H48", "+Linc", "+A0.2", "+Q9"]
    assert parse(o.povray_args()) == o
    assert "-A" in parse([]).povray_args()


def test_ini_style_options_on_the_command_line():
    """POV-Ray also takes Width=, Height=, Library_Path=, Antialias= on its command line."""
    from compare.options import parse, split_args
    pov, rest = split_args(["scene.pov", "Width=64", "Height=48", "Library_Path=inc", "Antialias=on",
                            "Antialias_Threshold=0.2", "Jitter=off"])
    assert rest == ["scene.pov"]
    o = parse(pov)
    assert (o.width, o.height, o.library_paths, o.antialias) == (64, 48, ("inc",), 0.2)
    assert o.antialias_settings().jitter == 0.0


def test_work_threads_go_to_povray_for_its_reference_only():
    """+WTn and Work_Threads=n: povc's image is the same with any threads, but POV-Ray's photon maps
    depend on its threads' order, so the reference it renders gets the count (the last said)."""
    opts = parse(["+W8", "+H6", "+WT2", "+WT1"])
    assert opts.povray_args().count("+WT1") == 1 and "+WT2" not in opts.povray_args()
    assert any("POV-Ray, when it renders the reference, uses 1" in n for n in opts.notes)
    assert opts.antialias_settings() is None and opts.quality == 9
