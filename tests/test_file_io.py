"""User files: #fopen #read #write #fclose, file_exists(), and the folders a scene may use
(sdl/directives/file_io.py, sdl/file_access.py).  Values are compared with POV-Ray 3.7's
#debug output; the restrictions are POV-Ray's povray.conf rules as povc applies them."""
import os
import subprocess
import sys
from pathlib import Path

import pytest

from compare.options import parse as parse_options
from debug_output import povc_lines, povray_lines, write_scene
from sdl import SceneError, load_scene
from sdl.binary_write import encoded

ROUND_TRIP = r'''#version 3.7;
#macro Show(N, V) #debug concat("|", N, " ", vstr(5, V, ",", 0, 6), "\n") #end
#fopen F "data.txt" write
#write (F, "\"hello\", ", 1.5, ",", <1,2,3>, ",", <1,2>, ", ", 12345678, ",", 1e-7, ",", 0.1+0.2, "\n")
#write (F, -2, ",", <1,2,3,4>, ",\"x\\\\y\",", <1,2,3,4,5>, ",", +3 -4, " ", 7, "\n")
#write (F, "++1, -2, <-1, +2 3>, 5 6 8")
#fclose F
#fopen G "data.txt" read
#read (G, S, A, B, C, D, E, H)
#debug concat("|", S, " ", str(strlen(S), 0, 0), "\n")
Show("A", A) Show("B", B) Show("C", C) Show("D", D) Show("E", E) Show("H", H)
#read (G, I, J, K, L)
Show("I", I) Show("J", J) #debug concat("|", K, "\n") Show("L", L)
#declare N = 0;
#while (defined(G))
  #read (G, M)
  #declare N = N + 1;
  Show(concat("M", str(N, 0, 0)), M)
#end
#debug concat("|end ", str(defined(G), 0, 0), " ", str(N, 0, 0), "\n")
#fopen W "log.txt" write
#write (W, 1, ",")
#fclose W
#fopen W "log.txt" append
#write (W, "\n", 42)
#fclose W
#fopen G "log.txt" read
#while (defined(G)) #read (G, Last) #end
Show("Last", Last)
#debug concat("|exists ", str(file_exists("data.txt"), 0, 0), str(file_exists("nothing.txt"), 0, 0), "\n")
'''


def test_round_trip_matches_povray_line_by_line(povray, tmp_path):
    """What #write writes and #read reads back (commas, lost tokens, the end of the file) as in POV-Ray."""
    scene = write_scene(tmp_path, "round_trip.pov", ROUND_TRIP)
    expected = povray_lines(povray, scene)
    written_by_povray = (tmp_path / "data.txt").read_bytes()
    assert len(expected) > 15
    (tmp_path / "data.txt").unlink()
    assert povc_lines(scene) == expected
    assert (tmp_path / "data.txt").read_bytes() == written_by_povray


def test_written_text_is_povrays_format(tmp_path):
    scene = write_scene(tmp_path, "w.pov", '#fopen F "out.txt" write\n'
                        '#write (F, 1, " ", 0.5, <1, 2.5, -3>, "a", <1,2>, 1e20, "\\n")\n#fclose F')
    load_scene(scene)
    assert (tmp_path / "out.txt").read_text() == "1 0.5<1,2.5,-3> a<1,2> 1e+20\n"


@pytest.fixture
def sandbox(tmp_path):
    """A scene folder with a subfolder, a library folder and a folder outside both."""
    for name in ("scene/sub", "lib", "outside"):
        (tmp_path / name).mkdir(parents=True)
    (tmp_path / "lib" / "table.txt").write_text("1, 2,")
    (tmp_path / "outside" / "secret.txt").write_text('"secret",')
    return tmp_path


def _load(sandbox, body, **kw):
    scene = write_scene(sandbox / "scene", "s.pov", body)
    return load_scene(scene, library_paths=[str(sandbox / "lib")], **kw)


@pytest.mark.parametrize("body, what", [
    ('#fopen F "/etc/passwd" read', "read from '/etc/passwd'"),
    ('#fopen F "../outside/secret.txt" read', "read from '../outside/secret.txt'"),
    ('#fopen F "sub/../../outside/secret.txt" read', "read from"),
    ('#fopen F "../outside/new.txt" write', "write to '../outside/new.txt'"),
    ('#fopen F "/tmp/povc-escape.txt" append', "write to '/tmp/povc-escape.txt'"),
    ('#fopen F "../lib/new.txt" write', "write to"),           # library paths are read-only
])
def test_files_outside_the_permitted_folders_are_refused(sandbox, body, what):
    with pytest.raises(SceneError) as e:
        _load(sandbox, body)
    message = str(e.value)
    assert message.startswith(f"{sandbox / 'scene' / 's.pov'}:1:") and what in message
    assert "a scene may" in message                   # the rule is named
    assert not (sandbox / "outside" / "new.txt").exists() and not (sandbox / "lib" / "new.txt").exists()
    assert not Path("/tmp/povc-escape.txt").exists()


def test_symbolic_links_cannot_lead_out(sandbox):
    """A link in the scene's folder to a file or a folder outside is judged by where it leads."""
    scene_dir = sandbox / "scene"
    os.symlink("/etc/passwd", scene_dir / "passwd")
    os.symlink(sandbox / "outside", scene_dir / "away")
    os.symlink(sandbox / "outside" / "planted.txt", scene_dir / "planted.txt")
    for body in ('#fopen F "passwd" read', '#fopen F "away/secret.txt" read',
                 '#fopen F "away/new.txt" write', '#fopen F "planted.txt" write'):
        with pytest.raises(SceneError, match="not permitted"):
            _load(sandbox, body)
    assert sorted(os.listdir(sandbox / "outside")) == ["secret.txt"]


def test_permitted_folders_and_the_users_own(sandbox):
    d = _load(sandbox, '#fopen F "table.txt" read #read (F, A, B)\n'           # a library path
                       '#fopen G "sub/out.txt" write #write (G, "ok") #fclose G\n'
                       '#declare E = file_exists("/etc/passwd");')
    assert (sandbox / "scene" / "sub" / "out.txt").read_text() == "ok"
    with pytest.raises(SceneError, match="not permitted"):
        _load(sandbox, '#fopen F "../outside/new.txt" write')
    _load(sandbox, '#fopen F "../outside/new.txt" write #write (F, 1) #fclose F',
          write_paths=[str(sandbox / "outside")])
    assert (sandbox / "outside" / "new.txt").read_text() == "1"
    _load(sandbox, f'#fopen F "{sandbox / "outside" / "secret.txt"}" read',
          read_paths=[str(sandbox / "outside")])


def test_file_exists_is_false_outside(sandbox):
    out = povc_lines(write_scene(sandbox / "scene", "e.pov",
                                 '#debug concat("|", str(file_exists("/etc/passwd"), 0, 0), '
                                 'str(file_exists("table.txt"), 0, 0), "\\n")'),
                     library_paths=[str(sandbox / "lib")])
    assert out == ["|01"]


def test_read_and_write_paths_are_options():
    opts = parse_options(["Read_Path=/data/in", "Write_Path=/data/out", "Write_Path=/x"])
    assert opts.read_paths == ("/data/in",) and opts.write_paths == ("/data/out", "/x")


def test_refusal_from_the_command_line(sandbox):
    """exit status 1, FILE:LINE:COL naming the path, no traceback, no image written."""
    scene = write_scene(sandbox / "scene", "bad.pov", 'sphere { 0, 1 }\n#fopen F "/etc/passwd" read')
    out = sandbox / "scene" / "bad.png"
    root = Path(__file__).resolve().parent.parent
    proc = subprocess.run([sys.executable, "-m", "compare.cli", "render", str(scene), "-o", str(out),
                           "+W16", "+H12"], cwd=root, capture_output=True, text=True, timeout=300,
                          env={**os.environ, "PYTHONPATH": str(root)})
    assert proc.returncode == 1
    assert f"bad.pov:2:" in proc.stderr and "/etc/passwd" in proc.stderr
    assert "Traceback" not in proc.stderr and not out.exists()


@pytest.mark.parametrize("body, message", [
    ('#fopen F "x.txt" sideways', "expected read, write or append"),
    ('#fopen F "missing.txt" read', "Cannot open user file missing.txt (read)"),
    ('#fopen F "x.txt" write\n#read (F, A)', "open for writing only"),
    ('#declare A = 1;\n#write (A, 1)', "needs a file identifier"),
    ('#fopen F "x.txt" write\n#declare B = F;', "file identifier 'F' can be used only"),
    ('#fopen F "x.txt" write\n#write (F, sint8 "a")', "#write's binary 'sint8' writes floats and vectors, not a string"),
])
def test_bad_file_directives_are_refused(tmp_path, body, message):
    with pytest.raises(SceneError) as e:
        load_scene(write_scene(tmp_path, "b.pov", body))
    assert message in str(e.value) and str(e.value).startswith(str(tmp_path / "b.pov"))


def test_fclose_after_the_end_of_the_file_drops_the_name(tmp_path):
    """As fileio.pov does: #read reaches the end (the file closes itself), then #fclose names it."""
    (tmp_path / "d.txt").write_text('"x", 5, <1,2,3>\n')
    d_scene = write_scene(tmp_path, "c.pov", '#fopen F "d.txt" read\n#read (F, S, N, V)\n#fclose F\n'
                          '#debug concat("|", S, str(N, 0, 0), vstr(3, V, ",", 0, 0), "\\n")')
    assert povc_lines(d_scene) == ['|x51,2,3']


END_OF_FILE = r'''#fopen F "two.txt" read
#read (F, A)
#read (F, B)
#read (F, C, D)
#ifdef (C) #debug "|C found\n" #else #debug "|C not found\n" #end
#ifdef (D) #debug "|D found\n" #else #debug "|D not found\n" #end
#debug concat("|defined(C) ", str(defined(C), 0, 0), " F ", str(defined(F), 0, 0), "\n")
#declare E = 7;
#fopen G "two.txt" read
#read (G, A, B, E)
#debug concat("|E ", str(E, 0, 1), "\n")
#declare C = 3;
#debug concat("|C ", str(C, 0, 1), "\n")
'''


def test_a_name_read_at_the_end_of_the_file_exists_without_a_value(povray, tmp_path):
    """POV-Ray adds the symbol before reading: #ifdef finds it; a declared one keeps its value."""
    (tmp_path / "two.txt").write_text("1, 2,\n")
    scene = write_scene(tmp_path, "eof.pov", END_OF_FILE)
    expected = povray_lines(povray, scene)
    assert expected == ["|C found", "|D not found", "|defined(C) 1 F 0", "|E 7.0", "|C 3.0"]
    assert povc_lines(scene) == expected


def test_using_a_name_read_at_the_end_of_the_file_is_an_error(tmp_path):
    """POV-Ray: 'Cannot assign uninitialized identifier.' at the use."""
    (tmp_path / "empty.txt").write_text("")
    scene = write_scene(tmp_path, "u.pov", '#fopen F "empty.txt" read\n#read (F, C)\n#declare X = C + 1;')
    with pytest.raises(SceneError) as e:
        load_scene(scene)
    assert f"{scene}:3:14: 'C' has no value" in str(e.value)


BINARY = r"""#declare V = <1, 300, -2.5>;
#fopen F "out.bin" write
#write (F, uint8 65 66.4 66.5, "|", sint8 -129 -1.5 127.6, "|", uint16le 258, uint16be 258, "|")
#write (F, sint16le -2, sint16be -2 V, sint32le 1e12 -70000, sint32be <1,2>, "|", uint8 V, 7, " ", 1.5, "\n")
#write (F, uint8 (1 + 2) * 3 <4, 5> 6 - 1, "end\n")
#fclose F
"""


def test_binary_write_writes_povrays_bytes(povray, tmp_path):
    """uint8 … sint32be: rounded, clamped, in byte order, up to the next comma; then text again."""
    scene = write_scene(tmp_path, "b.pov", BINARY)
    povray_lines(povray, scene)
    written_by_povray = (tmp_path / "out.bin").read_bytes()
    assert written_by_povray.startswith(b"ABC|\x80\x7f|\x02\x01\x01\x02|")
    (tmp_path / "out.bin").unlink()
    povc_lines(scene)
    assert (tmp_path / "out.bin").read_bytes() == written_by_povray


@pytest.mark.parametrize("fmt, numbers, expected", [
    ("uint8", [0.49, 0.5, -3, 256], b"\x00\x01\x00\xff"),
    ("sint8", [-128.4, -0.5, 1e9], b"\x80\x00\x7f"),            # -0.5 rounds half up to 0
    ("uint16le", [0x1234], b"\x34\x12"), ("uint16be", [0x1234], b"\x12\x34"),
    ("sint16le", [-2], b"\xfe\xff"), ("sint16be", [-40000], b"\x80\x00"),
    ("sint32le", [1], b"\x01\x00\x00\x00"), ("sint32be", [-1], b"\xff\xff\xff\xff"),
    ("uint8", [float("nan")], b"\x00"),
])
def test_binary_formats(fmt, numbers, expected):
    assert encoded(fmt, numbers) == expected
