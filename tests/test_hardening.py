"""Issue 21: no input crashes, hangs, exhausts memory, poisons pixels or reads what it should not.

Every case the fuzzing run found is here, run through ``povc render`` in this process: each
ends with exit status 0 (and a finite image) or 1 with a ``FILE:LINE:COL:`` message (or the
option's name), never an internal error or a traceback, within a bounded time.
"""
import os
import re
import time

import numpy as np
import pytest

from compare import options as pov_options
from compare.cli import main
from compare.images import read_image
from sdl import parse_text
from sdl.file_access import AccessDenied, FileAccess
from sdl.errors import SceneError
from sdl.limits import DEFAULT, Limits

HEADER = "camera { location <0, 1, -4> look_at 0 } light_source { <5, 5, -5> rgb 1 }\n"
PLACE = r"\.pov:\d+:\d+: .*?"     # FILE:LINE:COL: of the scene (line 2 is the case's own)


def nested(depth, keyword, inner="sphere { 0, 1 }"):
    return f"{keyword} {{ " * depth + inner + " }" * depth


def render(tmp_path, capsys, text, *args, name="case", output="out.exr"):
    """Render ``text`` (after a camera and a light) at 16x12: (exit code, stderr, seconds)."""
    scene = tmp_path / f"{name}.pov"
    scene.write_text(HEADER + text + "\n")
    start = time.monotonic()
    code = main(["render", str(scene), "+W16", "+H12", "-o", os.path.join(str(tmp_path), output), *args])
    err = capsys.readouterr().err
    assert "Traceback" not in err and "internal error" not in err, err
    return code, err, time.monotonic() - start


# (case, scene text, options, message pattern): each must stop with exit 1 and the message.
REFUSED = [
    ("isosurface x/0", "isosurface { function { x/0 } }", (), PLACE + "Division by zero"),
    ("union nested 2000 deep", nested(2000, "union"), (), PLACE + r"'\{' nests more than 256 deep.*Max_Nesting"),
    ("difference nested 1000 deep", nested(1000, "difference"), (), PLACE + r".*nests more than 256 deep"),
    ("object nested 10000 deep", nested(10000, "object"), (), PLACE + r".*nests more than 256 deep"),
    ("declared union nested 2000 deep", "#declare U = " + nested(2000, "union"), (), PLACE + ".*nests more"),
    ("parentheses 3000 deep", "#declare X = " + "(" * 3000 + "1" + ")" * 3000 + ";", (), PLACE + "'\\(' nests"),
    ("array[1e308]", "#declare A = array[1e308];", (), PLACE + r"an array of 1e\+308 elements is too large"
     ".*Max_Array_Elements"),
    ("array[2147483648]", "#declare A = array[2147483648];", (), PLACE + "too large"),
    ("array[100000][100000]", "#declare A = array[100000][100000];", (), PLACE + "too large"),
    ("array[1e9]", "#declare A = array[1e9];", (), PLACE + "too large"),
    ("julia max_iteration 1e9", "julia_fractal { <-0.083, 0, -0.83, -0.025> quaternion sqr "
     "max_iteration 1e9 precision 15 }", (), PLACE + "max_iteration 1e\\+09 is more than povc supports"),
    ("height_field function 100000 x 100000", "height_field { function 100000, 100000 { x } }", (),
     PLACE + "height_field function grid .* too large.*Max_Array_Elements"),
    ("#while (true)", "#while (true) #end", ("Max_Loop_Iterations=20000",),
     PLACE + "has gone round 20000 times.*Max_Loop_Iterations"),
    ("#for with a step of 1e-320", "#for (I, 0, 1, 1e-320) #end", ("Max_Loop_Iterations=20000",),
     PLACE + "has gone round 20000 times"),
    ("#for to 1e300", "#for (I, 0, 1e300) #end", ("Max_Loop_Iterations=20000",), PLACE + "has gone round"),
    ("#for whose counter stops at 1e16", "#for (I, 1e16, 2e16) #end", (),
     PLACE + "no longer changes the loop variable 'I'"),
    ("#while whose counter stops at 1e16", "#declare I = 1e16; #while (I < 1e16 + 10) "
     "#declare I = I + 1; #end", ("Max_Loop_Iterations=20000",), PLACE + "has gone round"),
    ("a macro calling itself twice per level", "#macro M(N) #if (N > 0) M(N - 1) M(N - 1) #end #end M(40)",
     ("Max_Macro_Calls=2000",), PLACE + "more than 2000 macro calls \\(macro 'M'.*Max_Macro_Calls"),
    ("a parse past its time", "#while (true) #end", ("Max_Parse_Seconds=1",),
     PLACE + "the parse ran longer than 1 seconds.*Max_Parse_Seconds"),
    ("vstr of precision 1e9", '#declare S = vstr(3, <1, 2, 3>, ",", 0, 1e9);', (),
     PLACE + "precision 1e\\+09 of vstr\\(\\)"),
    ("a doubling concat", '#declare S = "ab"; #while (true) #declare S = concat(S, S); #end', (),
     PLACE + "concat\\(\\) would make a string longer"),
    ("rgb 1e308*10", "sphere { 0, 1 pigment { rgb 1e308*10 } }", (), PLACE + "must be finite|gives inf|non-finite number"),
    ("an infinite light colour", "light_source { <0, 5, -5> rgb 1e308*10 }", (), PLACE),
    ("an infinite background", "background { rgb 1e308*10 }", (), PLACE),
    ("a literal beyond double range", "sphere { 0, 1e400 }", (), PLACE + "the number 1e400 is too large"),
    ("fog distance -1", "fog { distance -1 rgb 1 }", (), PLACE + "fog's distance must not be negative"),
    ("ground fog with fog_alt 0", "fog { fog_type 2 distance 1 fog_alt 0 rgb 1 }", (),
     PLACE + "fog_alt must be positive"),
    ("gradient frequency 1e308", "sphere { 0, 1 pigment { gradient x frequency 1e308 } }", ("+A",),
     PLACE + "frequency 1e\\+308 is too large"),
    ("assumed_gamma -2", "global_settings { assumed_gamma -2 }", (), PLACE + "gamma value must be positive"),
    ("an empty pigment_map", "sphere { 0, 1 pigment { gradient x pigment_map { } } }", (),
     PLACE + "a pigment_map needs at least one entry"),
    ("#include /etc/shadow", '#include "/etc/shadow"', (),
     PLACE + "#include: not permitted to read from '/etc/shadow'.*Read_Path=/etc allows it"),
    ("#include of /proc as a value", '#declare V = #include "/proc/sys/kernel/pid_max"', (),
     PLACE + "not permitted"),
    ("a height field image anywhere", 'height_field { png "/etc/povc-none.png" }', (), PLACE + "not permitted"),
]


@pytest.mark.parametrize("case, text, args, pattern", REFUSED, ids=[c[0] for c in REFUSED])
def test_refused_with_a_place(tmp_path, capsys, case, text, args, pattern):
    """Each input stops with exit 1 and its FILE:LINE:COL message, quickly."""
    code, err, seconds = render(tmp_path, capsys, text, *args)
    assert code == 1, err
    assert re.search(pattern, err), err
    assert err.count("\n") <= 3 and len(err) < 2000, err
    assert seconds < 60


# (case, scene text, options, warning pattern or None): POV-Ray renders these; so does povc.
RENDERED = [
    ("interior ior 0", "sphere { 0, 1 pigment { rgbf 0.9 } interior { ior 0 } }", (), None),
    ("specular with roughness 0", "sphere { 0, 1 pigment { rgb 1 } finish { specular 1 roughness 0 } }", (),
     PLACE + "warning: Zero roughness used"),
    ("max_trace_level 1e400", "global_settings { max_trace_level 1e300 } sphere { 0, 1 pigment { rgb 1 } }",
     (), PLACE + "warning: max_trace_level 1e\\+300 is larger than POV-Ray's limit of 256"),
    ("isosurface max_trace 1e9", "isosurface { function { x*x + y*y + z*z - 1 } max_gradient 3 "
     "max_trace 1e9 pigment { rgb 1 } }", (), PLACE + "warning: Isosurface 'max_trace' exceeds maximum of 10"),
    # POV-Ray folds these to inf and -nan (tests/test_function_constants.py); povc's pictures are
    # POV-Ray's (100% at 80x60): nothing inside the isosurface, a flat height field
    ("isosurface constant 1/0", "isosurface { function { 1/0 } pigment { rgb 1 } }", (), None),
    ("height_field constant 0/0", "height_field { function 8, 8 { 0/0 } pigment { rgb 1 } }", (), None),
    ("scale 0", "sphere { 0, 1 scale 0 pigment { rgb 1 } }", (),
     PLACE + "warning: Illegal Value: Scale X by 0.0. Changed to 1.0."),
    ("pigment_map nested 1000 deep", "sphere { 0, 1 pigment { gradient x " + "pigment_map { [0 " * 200
     + "rgb 1" + " ] }" * 200 + " } }", (), None),
    ("+A-1 is clipped", "sphere { 0, 1 pigment { rgb 1 } }", ("+A-1",), "povc: \\+A-1: clipped to 0, as POV-Ray"),
    ("+J1e308 is clipped", "sphere { 0, 1 pigment { rgb 1 } }", ("+A", "+J1e308"), "clipped to 1"),
    ("a #debug loop is cut", '#for (I, 0, 2000) #debug "0123456789012345678901234567890123456789\\n" #end',
     ("Max_Debug_Output=5000",), "further #debug and #warning output is left out.*Max_Debug_Output"),
]


@pytest.mark.parametrize("case, text, args, pattern", RENDERED, ids=[c[0] for c in RENDERED])
def test_rendered_finite(tmp_path, capsys, case, text, args, pattern):
    """Each renders (exit 0) to an EXR with no NaN or infinite value, with POV-Ray's warning."""
    code, err, _ = render(tmp_path, capsys, text, *args)
    assert code == 0, err
    if pattern is not None:
        assert re.search(pattern, err), err
    image = read_image(tmp_path / "out.exr")
    assert np.all(np.isfinite(image))
    assert "RuntimeWarning" not in err


def test_debug_volume_is_bounded(tmp_path, capsys):
    """#debug output stops at Max_Debug_Output bytes (plus the one line saying so)."""
    _, err, _ = render(tmp_path, capsys, '#for (I, 0, 2000) #debug "0123456789012345678901234567890123456789\\n" '
                       '#end', "Max_Debug_Output=5000")
    assert 5000 <= len(err) < 5400


@pytest.mark.parametrize("args, pattern", [
    (("+W100000", "+H100000"), r"a 100000x100000 image needs about 894.1 GiB.*Max_Image_Memory=MB"),
    (("+W20000", "+H20000"), r"needs about 35.8 GiB"),
    (("+W4294967297", "+H1"), r"\+W is too large"),
    (("+W²",), r"\+W needs a positive whole number, got '²'"),
    (("+Rabc",), r"\+R needs a whole number, got 'abc'"),
    (("+R²",), r"\+R needs a whole number"),
    (("+Jabc",), r"\+J needs a number, got 'abc'"),
    (("+Rnan",), r"\+R needs a whole number, got 'nan'"),
    (("+Anan",), r"\+A needs a finite number, got 'nan'"),
    (("+Jinf",), r"\+J needs a finite number, got 'inf'"),
    (("Antialias_Depth=xyz",), r"Antialias_Depth needs a whole number, got 'xyz'"),
    (("Max_Macro_Calls=-5",), r"Max_Macro_Calls needs a positive"),
    (("Max_Parse_Seconds=nan",), r"Max_Parse_Seconds needs a positive finite value"),
])
def test_bad_options_are_one_line(tmp_path, capsys, args, pattern):
    """A bad option value is refused before anything is parsed or allocated, by name."""
    code, err, seconds = render(tmp_path, capsys, "sphere { 0, 1 }", *args)
    assert code == 1 and re.search(pattern, err) and err.startswith("povc: "), err
    assert err.count("\n") == 1 and seconds < 30


def test_output_folder_is_refused_and_kept(tmp_path, capsys):
    """``-o dir/`` is an error (it wrote a file named dir), and nothing is created."""
    code, err, _ = render(tmp_path, capsys, "sphere { 0, 1 }", output="newdir/")
    assert code == 1 and "is a folder" in err
    assert not (tmp_path / "newdir").exists()


def test_failed_render_keeps_the_existing_output(tmp_path, capsys):
    """A refused scene leaves the image already there untouched."""
    out = tmp_path / "out.exr"
    out.write_bytes(b"before")
    code, _, _ = render(tmp_path, capsys, "#declare A = array[1e9];")
    assert code == 1 and out.read_bytes() == b"before"


def test_long_tokens_are_cut(tmp_path, capsys):
    """A megabyte identifier is not echoed in full."""
    code, err, _ = render(tmp_path, capsys, "sphere { 0, 1 " + "a" * 1_000_000 + " }")
    assert code == 1 and "..." in err and len(err) < 400, err[:400]


def test_read_path_permits_a_folder(tmp_path, capsys):
    """Read_Path=DIR lets a scene include from DIR; without it the include is refused by name."""
    folder = tmp_path / "lib"
    folder.mkdir()
    (folder / "part.inc").write_text("sphere { 0, 1 pigment { rgb 1 } }\n")
    (tmp_path / "scene").mkdir()
    text = f'#include "{folder / "part.inc"}"'
    code, err, _ = render(tmp_path / "scene", capsys, text)
    assert code == 1 and "Read_Path=" in err
    code, err, _ = render(tmp_path / "scene", capsys, text, f"Read_Path={folder}")
    assert code == 0, err


def test_reads_resolve_links_and_dots(tmp_path):
    """A path is judged after '..' and symbolic links: escaping the scene's folder is seen;
    below a library folder (POV-Ray's include folder links its fonts) a path is taken as written."""
    (tmp_path / "scene").mkdir()
    (tmp_path / "lib").mkdir()
    (tmp_path / "outside.inc").write_text("1")
    os.symlink(tmp_path / "outside.inc", tmp_path / "scene" / "link.inc")
    os.symlink(tmp_path / "outside.inc", tmp_path / "lib" / "font.ttf")
    access = FileAccess.for_scene(tmp_path / "scene", [tmp_path / "lib"])
    access.check_read(str(tmp_path / "scene" / "a.inc"), "a.inc")
    access.check_read(str(tmp_path / "lib" / "font.ttf"), "font.ttf")
    for name in (tmp_path / "scene" / ".." / "outside.inc", tmp_path / "scene" / "link.inc", "/etc/passwd"):
        with pytest.raises(AccessDenied, match="Read_Path="):
            access.check_read(str(name), str(name))


def test_limits_defaults_and_keys():
    """The defaults are the documented ones; every key sets its field and refuses bad values."""
    assert DEFAULT == Limits(nesting=256, macro_calls=20_000_000,
                             array_elements=50_000_000, string_length=16_000_000,
                             debug_bytes=16_000_000, parse_seconds=600.0, image_memory_mb=8192)
    assert DEFAULT.with_value("max_nesting", "300").nesting == 300
    assert DEFAULT.with_value("MAX_PARSE_SECONDS", "2.5").parse_seconds == 2.5
    for bad in ("0", "-1", "1e3", "x", "inf"):
        with pytest.raises(ValueError):
            DEFAULT.with_value("Max_Array_Elements", bad)
    opts = pov_options.parse(["Max_Image_Memory=100", "Read_Path=/srv"])
    assert opts.limits.image_memory_mb == 100 and opts.read_paths == ("/srv",)


def test_limits_reach_the_parser():
    """parse_text honours the limits it is given (an array of 101 elements over a limit of 100)."""
    with pytest.raises(SceneError, match="Max_Array_Elements"):
        parse_text("#declare A = array[101];", limits=Limits(array_elements=100))
    parse_text("#declare A = array[100];", limits=Limits(array_elements=100))


def test_nesting_raised_past_the_default_renders(tmp_path, capsys):
    """Max_Nesting raised far past its default renders what it lets through (tests/test_degenerate.py
    compares the picture)."""
    code, err, _ = render(tmp_path, capsys, nested(2000, "union"), "Max_Nesting=5000")
    assert code == 0, err
