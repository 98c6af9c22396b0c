"""``povc`` read as ``povray`` is read: the same switches and INI files, run through both.

Each test runs real POV-Ray 3.7 and povc in two copies of one folder with the
same arguments, then compares what each wrote: the file names, their bit
depth and channels, and the pixels (>= 99.5% within 2/255).  POV-Ray gets a
fresh HOME and an INI file of its own (``$POVINI``) that only sets its
include folder, so no system ``povray.ini`` changes its defaults.
"""
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from compare.ini import IniError, parse_ini, split_spec
from compare.metrics import difference_metrics
from compare.options import OptionsError, parse

ROOT = Path(__file__).resolve().parent.parent
MATCH_PCT = 99.5

# Reflection, refraction, a textured plane and shadows: what POV-Ray's quality levels touch.
SCENE = """#version 3.7;
global_settings { assumed_gamma 1.0 }
#ifndef (Radius) #declare Radius = 0.8; #end
camera { location <0, 1.2, -4> look_at <0, 0.4, 0> }
light_source { <3, 5, -4> color rgb 1 }
plane { y, -0.5 pigment { checker color rgb 0.9 color rgb 0.2 scale 0.5 } }
sphere { <-0.9, 0.3, 0>, Radius pigment { color rgb <0.8, 0.2, 0.1> }
         finish { reflection 0.4 specular 0.5 } }
sphere { <0.9, 0.3, 0>, 0.6 pigment { color rgbf <1, 1, 1, 0.9> }
         interior { ior 1.5 } }
"""


def _povray_env(home: Path, include_dir) -> dict:
    conf = home / ".povray" / "3.7"
    conf.mkdir(parents=True, exist_ok=True)
    (conf / "povray.conf").write_text("[File I/O Security]\nnone\n[Shellout Security]\nforbidden\n")
    ini = home / "defaults.ini"
    ini.write_text(f'Library_Path="{include_dir}"\n' if include_dir else "\n")
    env = {k: v for k, v in os.environ.items() if not k.startswith("POV")}
    env.update(HOME=str(home), POVINI=str(ini))
    return env


def _povc_env() -> dict:
    path = os.pathsep.join(filter(None, [str(ROOT), os.environ.get("PYTHONPATH")]))
    return dict(os.environ, PYTHONPATH=path)


class Side:
    """One program's run: exit status, messages, and the files it wrote (relative names)."""

    def __init__(self, folder: Path, proc, before: set):
        self.folder, self.code = folder, proc.returncode
        self.log = proc.stdout + proc.stderr
        self.written = sorted(p for p in _files(folder) if p not in before)


def _files(folder: Path) -> set:
    return {str(p.relative_to(folder)) for p in folder.rglob("*") if p.is_file()}


@pytest.fixture
def run_both(povray, tmp_path):
    """``(args, files=None) -> (povray Side, povc Side)``: the same arguments in two folders
    holding ``scene.pov`` (SCENE) and ``files`` ({relative name: text}; a name ending in
    ``/`` makes a folder)."""

    def run(args, files=None):
        sides = []
        for name in ("povray", "povc"):
            folder = tmp_path / name
            folder.mkdir()
            (folder / "scene.pov").write_text(SCENE)
            for rel, text in (files or {}).items():
                if rel.endswith("/"):
                    (folder / rel).mkdir(parents=True, exist_ok=True)
                else:
                    (folder / rel).write_text(text)
            before = _files(folder)
            if name == "povray":
                command = [povray.exe, *args]
                env = _povray_env(tmp_path / "home", povray.include_dir)
            else:
                command = [sys.executable, "-m", "compare.cli", *args]
                env = _povc_env()
            proc = subprocess.run(command, cwd=folder, capture_output=True, text=True,
                                  errors="replace", env=env, timeout=300)
            sides.append(Side(folder, proc, before))
        return tuple(sides)

    return run


def _read(path: Path):
    """(nchannels, OpenImageIO format name, pixels as 8-bit sRGB codes)."""
    import OpenImageIO as oiio
    from tracer.image import to_uint8

    inp = oiio.ImageInput.open(str(path))
    assert inp is not None, oiio.geterror()
    spec = inp.spec()
    pixels = inp.read_image(0, 0, 0, spec.nchannels, oiio.FLOAT)
    inp.close()
    fmt = str(spec.format)
    rgb = np.asarray(pixels)[..., :3]
    if fmt in ("half", "float"):
        codes = to_uint8(rgb)                       # linear light, as EXR and HDR hold it
    else:
        codes = np.floor(rgb * 255 + 0.5).astype(np.uint8)
    return spec.nchannels, fmt, codes


def assert_same_output(ref: Side, ours: Side, *, pct=MATCH_PCT):
    assert ref.code == 0, ref.log[-2000:]
    assert ours.code == 0, ours.log[-2000:]
    assert ours.written == ref.written and ref.written, (ref.written, ours.written)
    for name in ref.written:
        ref_channels, ref_fmt, ref_px = _read(ref.folder / name)
        our_channels, our_fmt, our_px = _read(ours.folder / name)
        assert (our_channels, our_fmt) == (ref_channels, ref_fmt), name
        assert our_px.shape == ref_px.shape, name
        m = difference_metrics(ref_px, our_px)
        assert m["pct_within_2_255"] >= pct, (name, m)


# ---- images and file names, against POV-Ray ---------------------------------

def test_input_name_without_extension(run_both):
    """``+Iscene`` reads scene.pov and writes scene.png, as POV-Ray does."""
    assert_same_output(*run_both(["+Iscene", "+W16", "+H12", "-D"]))


def test_minus_value_switches_read_as_plus(run_both):
    """``-w48 -h36`` (as POV-Ray's own scenes write it) sets the size, as in POV-Ray."""
    assert_same_output(*run_both(["scene.pov", "-w48", "-h36", "-d"]))


def test_scene_then_switches_renders_as_povray(run_both):
    """``povc scene.pov +W64 +H48`` writes scene.png as POV-Ray does, the same picture."""
    assert_same_output(*run_both(["scene.pov", "+W64", "+H48", "-D"]))


@pytest.mark.parametrize("file_type", ["N", "N16", "N8", "E", "H", "T", "T16", "C", "P", "P16", "B", "J"])
def test_output_file_types(run_both, file_type):
    """Each +F format: the same file name, channels, bit depth and picture."""
    ref, ours = run_both(["+W48", "+H36", "-D", f"+F{file_type}", "scene.pov"])
    assert_same_output(ref, ours)


@pytest.mark.parametrize("output", ["foo", "out.", "sub/", "bar.xyz", "baz.png", "q.PNG",
                                    "sub/named.tga"])
def test_output_names(run_both, output):
    """+O names the file as POV-Ray does: extensions added or kept, folders ending in '/'."""
    ref, ours = run_both(["scene.pov", "+W16", "+H12", "-D", "+FT", f"+O{output}"],
                         files={"sub/": ""})
    assert_same_output(ref, ours)


@pytest.mark.parametrize("quality", ["+Q9", "+Q10", "+Q11", "Quality=9"])
def test_full_quality_levels_match(run_both, quality):
    """+Q9 (the default), +Q10 and +Q11 are POV-Ray's full quality: the same picture."""
    assert_same_output(*run_both(["scene.pov", "+W64", "+H48", "-D", quality]))


FOGGY = SCENE + "fog { distance 3 color rgb <0.6, 0.7, 0.9> }\n"


@pytest.mark.parametrize("quality", ["+Q8", "+Q9"])
def test_quality_8_drops_fog_as_povray_does(run_both, quality):
    """+Q8 is +Q9 without fog (and media, radiosity, photons and subsurface light)."""
    ref, ours = run_both(["foggy.pov", "+W64", "+H48", "-D", quality], files={"foggy.pov": FOGGY})
    assert_same_output(ref, ours)


MISTY = SCENE + ("media { absorption 0.3 }\n"
                 "box { <-3, -0.5, -3>, <3, 3, 3> pigment { rgbf 1 } hollow interior { media { emission 0.2 } } }\n")


@pytest.mark.parametrize("quality", ["+Q8", "+Q9"])
def test_quality_8_drops_media_as_povray_does(run_both, quality):
    """+Q8 leaves out the atmosphere's and the objects' media too."""
    ref, ours = run_both(["misty.pov", "+W48", "+H36", "-D", quality], files={"misty.pov": MISTY})
    assert_same_output(ref, ours)


def test_quality_8_differs_from_9_when_there_is_fog(run_both):
    """The +Q8 test above means something: POV-Ray's +Q8 picture and povc's +Q9 (with fog)
    differ on most pixels."""
    ref, _ = run_both(["foggy.pov", "+W32", "+H24", "-D", "+Q8", "+Ofoggy8.png"],
                      files={"foggy.pov": FOGGY})
    _, _, q8 = _read(ref.folder / "foggy8.png")
    proc = subprocess.run([sys.executable, "-m", "compare.cli", "foggy.pov", "+W32", "+H24",
                           "+Q9", "+Ofoggy9.png"], cwd=ref.folder, env=_povc_env(),
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    _, _, q9 = _read(ref.folder / "foggy9.png")
    assert difference_metrics(q8, q9)["pct_within_2_255"] < 50


def test_quality_8_drops_subsurface_light():
    """compare.quality draws +Q8 as the scene without fog and media, and without subsurface light (POV-Ray
    turns subsurface light transport off below +Q9, and its finishes diffuse light again)."""
    import sdl
    from compare.quality import at_quality

    scene = sdl.parse_text("#version 3.7;\nglobal_settings { subsurface { } }\ncamera { location -4 look_at 0 }\n"
                           "sphere { 0, 1 finish { subsurface { translucency 1 } } }\n")
    assert scene.settings.subsurface is not None
    assert at_quality(scene, 8).settings.subsurface is None


INI = """; render settings
Width=40   ; a comment after a value
Height = 30
Antialias=Off
# another comment
[Small]
Width=20
Height=15
Output_File_Name=small/
[Big]
Width=64
Height=48
+A0.3 +R2
Declare=Radius=0.4
Output_File_Type=C
"""


@pytest.mark.parametrize("args", [
    ["scene.pov", "render.ini", "-D"],
    ["scene.pov", "render.ini[small]", "-D"],
    ["render.ini[Big]", "scene.pov", "-D"],
    ["render.ini[Big]", "+W32", "+H24", "scene.pov", "-D"],     # later ones win
    ["+W32", "+H24", "render.ini[Big]", "scene.pov", "-D"],
    ["input.ini", "-D"],
])
def test_ini_files_resolve_as_povray(run_both, args):
    """INI files and switches in any order, sections, Declare, folders: what POV-Ray writes."""
    files = {"render.ini": INI, "small/": "",
             "input.ini": "Input_File_Name=scene.pov\nWidth=24\nHeight=18\n"
                          "Output_File_Name=renamed.png\nOutput_File_Type=N\n"}
    assert_same_output(*run_both(args, files=files))


def test_povrays_own_quickres_ini_section_from_a_library_folder(run_both, povray):
    """POV-Ray's quickres.ini, found in a +L folder, with a section named with spaces
    (POV-Ray's command line splits such a name at the spaces; an INI file's quotes keep it)."""
    if povray.include_dir is None or not (povray.include_dir.parent / "ini" / "quickres.ini").is_file():
        pytest.skip("POV-Ray's ini folder is not installed")
    folder = povray.include_dir.parent / "ini"
    files = {"quick.ini": 'Include_Ini="quickres.ini[160x120, AA 0.3]"\n'}
    assert_same_output(*run_both(["scene.pov", f"+L{folder}", "quick.ini", "-D"], files=files))


def test_library_path_reaches_includes(run_both):
    """Library_Path= and +L folders are searched for #include files, as POV-Ray does."""
    files = {"inc/": "", "inc/size.inc": "#declare Radius = 0.5;\n",
             "uses.pov": '#include "size.inc"\n' + SCENE, "lib.ini": "Library_Path=inc\n"}
    assert_same_output(*run_both(["uses.pov", "lib.ini", "+W32", "+H24", "-D"], files=files))


def test_declare_on_the_command_line_reaches_the_scene(run_both):
    assert_same_output(*run_both(["scene.pov", "+W48", "+H36", "-D", "Declare=Radius=0.3"]))


def test_no_output_file_with_minus_f(run_both):
    ref, ours = run_both(["scene.pov", "+W16", "+H12", "-D", "-F"])
    assert ref.code == ours.code == 0
    assert ref.written == ours.written == []


def test_unknown_switch_fails_in_both(run_both):
    """An unknown switch: both exit 1 and write nothing; povc names it in one line."""
    ref, ours = run_both(["scene.pov", "+W16", "+H12", "-D", "+Zap"])
    assert ref.code == ours.code == 1
    assert ref.written == ours.written == []
    assert ours.log.strip().count("\n") == 0 and "+Zap" in ours.log


def test_unknown_ini_key_fails_in_both(run_both):
    ref, ours = run_both(["scene.pov", "bad.ini", "-D"], files={"bad.ini": "Width=20\nWidht=40\n"})
    assert ref.code == ours.code == 1
    assert ref.written == ours.written == []
    assert ours.log.strip() == "povc: bad.ini:2: Widht: unknown POV-Ray INI option"


@pytest.mark.parametrize("args", [["bad.ini"], ["+Onowhere/x.png"], ["+Imissing.pov"]])
def test_bad_input_exit_status_matches_povray(run_both, args):
    """A malformed INI line, an output folder that does not exist, a missing scene: exit 1
    in both, nothing written; povc says it in one line."""
    ref, ours = run_both(["+W16", "+H12", "-D", *args],
                         files={"bad.ini": "Input_File_Name=scene.pov\nthis is = not an option\n"})
    assert ref.code == ours.code == 1
    assert ref.written == ours.written == []
    assert ours.log.strip().count("\n") == 0 and "Traceback" not in ours.log


# ---- povc's refusals (exit 1, one line, no file touched) -----------------------

def _povc(folder: Path, *args):
    proc = subprocess.run([sys.executable, "-m", "compare.cli", *args], cwd=folder,
                          capture_output=True, text=True, env=_povc_env(), timeout=300)
    return proc.returncode, proc.stdout, proc.stderr


@pytest.mark.parametrize("args, named", [
    (["+AMx"], "+AM needs a whole number"),
    (["+SC-1"], "+SC-1: Invalid start column or row"),
    (["+KLA"], "+KLA: clockless animation"),
    (["+KFFx"], "+KFF needs a whole number"),
    (["+FN12"], "12 bits per colour"),
    (["+FNG"], "greyscale"),
    (["+FS"], "unrecognised output file format"),
    (["+DX=1"], "Declare=NAME=VALUE"),
    (["bad.ini"], "bad.ini:2: expected 'Key=Value'"),
    (["good.ini[Nope]"], "good.ini: no section [Nope]"),
    (["missing.ini"], "cannot open INI file 'missing.ini'"),
    (["+Onowhere/x.png"], "no folder nowhere"),
    (["All_Console=On"], "All_Console: console and message files"),
])
def test_refusals_are_one_line_exit_1_and_touch_nothing(tmp_path, args, named):
    (tmp_path / "scene.pov").write_text(SCENE)
    (tmp_path / "scene.png").write_bytes(b"old")
    (tmp_path / "bad.ini").write_text("Width=20\nthis is = not an option\n")
    (tmp_path / "good.ini").write_text("Width=20\n[Fast]\nHeight=10\n")
    code, out, err = _povc(tmp_path, "scene.pov", "+W8", "+H6", *args)
    assert code == 1, (out, err)
    assert named in err and err.strip().count("\n") == 0 and "Traceback" not in err
    assert (tmp_path / "scene.png").read_bytes() == b"old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.ini", "good.ini", "scene.png",
                                                          "scene.pov"]


def test_display_is_noted_and_the_render_goes_on(tmp_path):
    (tmp_path / "scene.pov").write_text(SCENE)
    code, _, err = _povc(tmp_path, "scene.pov", "+W8", "+H6", "+D")
    assert code == 0 and "no display here" in err
    assert (tmp_path / "scene.png").is_file()


def test_render_subcommand_reads_an_ini_file(tmp_path):
    """``povc render x.ini`` reads it as an INI file (it used to be parsed as SDL)."""
    (tmp_path / "scene.pov").write_text(SCENE)
    (tmp_path / "x.ini").write_text("Input_File_Name=scene.pov\nWidth=12\nHeight=9\n")
    code, out, err = _povc(tmp_path, "render", "x.ini")
    assert code == 0, err
    assert "12x9" in out and (tmp_path / "scene.png").is_file()


# ---- the INI reader and the option table, without renders ----------------------

def test_ini_comments_quotes_and_lists():
    entries = parse_ini('; c\nLibrary_Path="a dir", b ; two\n+W10 +H"20"\n  # c\nscene.pov\n',
                        "x.ini")
    assert [(e.kind, e.key, e.value, e.where) for e in entries] == [
        ("option", "Library_Path", "a dir", "x.ini:2"), ("option", "Library_Path", "b", "x.ini:2"),
        ("switch", "+W10", None, "x.ini:3"), ("switch", "+H20", None, "x.ini:3"),
        ("name", "scene.pov", None, "x.ini:5")]


def test_ini_sections_are_case_insensitive_and_the_top_is_always_read():
    text = "Width=1\n[A]\nWidth=2\n[b]\nWidth=3\n"
    assert [e.value for e in parse_ini(text, "x.ini")] == ["1"]
    assert [e.value for e in parse_ini(text, "x.ini", "B")] == ["1", "3"]
    with pytest.raises(IniError, match=r"x.ini: no section \[c\]"):
        parse_ini(text, "x.ini", "c")


@pytest.mark.parametrize("text, message", [
    ("=64\n", "x.ini:1: expected 'Key=Value'"),
    ("Width=\n", "x.ini:1: Width= has no value"),
    ("[Open\n", "x.ini:1: a section header"),
    ('Output_File_Name="a\n', "x.ini:1: the value of Output_File_Name has no closing quote"),
])
def test_malformed_ini_lines(text, message):
    with pytest.raises(IniError, match=message.replace("[", r"\[")):
        parse_ini(text, "x.ini")


def test_split_spec():
    assert split_spec("a.ini[Fast]") == ("a.ini", "Fast")
    assert split_spec("a.ini") == ("a.ini", None)


def test_options_from_keys_match_switches():
    by_keys = parse(["Width=64", "Height=48", "Antialias=on", "Antialias_Threshold=0.1",
                     "Antialias_Depth=2", "Jitter=off", "Output_File_Type=N",
                     "Bits_Per_Color=16", "Declare=A=2", 'Declare=S="x y"'])
    assert (by_keys.width, by_keys.height, by_keys.antialias) == (64, 48, 0.1)
    assert by_keys.antialias_settings().depth == 2 and by_keys.antialias_settings().jitter == 0
    assert (by_keys.output_type, by_keys.bits_per_color) == ("N", 16)
    assert by_keys.declares == (("A", 2.0), ("S", "x y"))


def test_unknown_switch_in_an_ini_file_names_its_line(tmp_path):
    """The INI file's line is named, even after an unknown switch on the command line."""
    (tmp_path / "s.ini").write_text("+W10\n+Zz\n")
    with pytest.raises(OptionsError, match=r"s.ini:2: unknown POV-Ray switch \+Zz"):
        parse(["+Yy", str(tmp_path / "s.ini")])


def test_antialias_threshold_alone_does_not_turn_it_on():
    assert parse(["Antialias_Threshold=0.1"]).antialias is None
    assert parse(["Antialias_Threshold=0.1", "+A"]).antialias == 0.1
    assert parse(["-A0.2"]).antialias is None


def test_switches_off_that_povc_never_does_are_taken():
    """-UA, -V, -P, -GA: POV-Ray's features turned off are what povc does anyway."""
    o = parse(["-UA", "-V", "-P", "-GA", "-GS", "-D"])
    assert not o.display and not o.output_alpha
    assert parse(["+UA"]).output_alpha and not parse(["+UA", "Output_Alpha=off"]).output_alpha
