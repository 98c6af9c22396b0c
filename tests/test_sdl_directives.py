"""The directive evaluator: declarations, conditionals, loops, macros, includes."""
import os
import re
import subprocess

import pytest

from compare.options import parse as parse_options
from sdl import POVRAY_INCLUDE_DIRS, SceneError, load_scene, parse_text
from sdl.loader import parse_declarations as declared


def test_declare_and_local_scopes():
    d = declared("""
        #declare A = 1;
        #macro M(P)
          #local A = P * 10;      // local to the call: the global A is untouched
          #declare B = A;         // but #declare writes the global table
        #end
        M(2)
        #local C = 3;             // #local in the main file is global
    """)
    assert (d["A"], d["B"], d["C"]) == (1.0, 20.0, 3.0)


def test_undef_and_ifdef():
    d = declared("""
        #declare A = 1; #undef A
        #ifdef (A) #declare R1 = 1; #else #declare R1 = 0; #end
        #ifndef (A) #declare R2 = 1; #end
        #declare R3 = defined(R2) + defined(Nope);
    """)
    assert (d["R1"], d["R2"], d["R3"]) == (0.0, 1.0, 1.0)


@pytest.mark.parametrize("n, expected", [(0, "zero"), (1, "one"), (2, "two"), (7, "many")])
def test_if_elseif_else(n, expected):
    d = declared(f"""
        #declare N = {n};
        #if (N = 0) #declare R = "zero";
        #elseif (N = 1) #declare R = "one";
        #elseif (N = 2) #declare R = "two";
        #else #declare R = "many";
        #end
    """)
    assert d["R"] == expected


def test_skipped_branches_may_hold_anything():
    scene = parse_text("""
        #if (0)
          lathe { this is not even valid $ } #while (1) #end #macro X() #end
          #if (1) nonsense #else more nonsense #end
        #else
          sphere { 0, 1 }
        #end
    """)
    assert len(scene.objects) == 1


def test_while_and_for():
    d = declared("""
        #declare S = 0; #declare I = 0;
        #while (I < 5) #declare S = S + I; #declare I = I + 1; #end
        #declare F = 0;
        #for (J, 1, 10, 3) #declare F = F + J; #end     // 1 4 7 10
        #declare G = 0;
        #for (K, 3, 1, -1) #declare G = G * 10 + K; #end
        #for (L, 1, 0) #declare Never = 1; #end
    """)
    assert (d["S"], d["F"], d["G"]) == (10.0, 22.0, 321.0) and "Never" not in d


def test_switch_case_range_break():
    src = """
        #declare R = "";
        #switch (V)
          #case (1) #declare R = "one"; #break
          #range (2, 4) #declare R = "two-four"; #break
          #else #declare R = "other";
        #end
    """
    got = [declared(f"#declare V = {v};" + src)["R"] for v in (1, 3, 9)]
    assert got == ["one", "two-four", "other"]


def test_break_leaves_a_while():
    d = declared("#declare I = 0; #while (1) #declare I = I + 1; #if (I = 3) #break #end #end")
    assert d["I"] == 3.0


def test_macro_returning_a_value_in_an_expression():
    d = declared("""
        #macro Sq(X) (X * X) #end
        #macro Hyp(A, B) sqrt(Sq(A) + Sq(B)) #end
        #declare H = 2 * Hyp(3, 4);
    """)
    assert d["H"] == 10.0


def test_macro_recursion_depth_200():
    d = declared("""
        #macro Sum(N)
          #if (N <= 0) 0
          #else
            #local Rest = Sum(N - 1);
            (N + Rest)
          #end
        #end
        #declare S = Sum(200);
    """)
    assert d["S"] == 20100.0


def test_recursive_macro_emits_objects():
    scene = parse_text("""
        #macro Chain(N) #if (N > 0) sphere { <N, 0, 0>, 0.5 } Chain(N - 1) #end #end
        union { Chain(250) }
    """)
    assert len(scene.objects[0].items) == 250


def test_macro_arguments_are_values():
    d = declared("""
        #macro Set(A) #declare Out = A; #end
        #declare X = 1;
        Set(X + 1)
        #declare X = 5;
    """)
    assert d["Out"] == 2.0


def test_include_from_scene_folder_and_library_path(tmp_path):
    lib = tmp_path / "lib"
    lib.mkdir()
    (tmp_path / "local.inc").write_text("#declare FromLocal = 1;\n")
    (lib / "shared.inc").write_text("#local Hidden = 5;\n#declare FromLib = Hidden + 1;\n")
    scene = tmp_path / "scene.pov"
    scene.write_text('#include "local.inc"\n#include "shared.inc"\n'
                     '#ifdef (Hidden) #error "locals of an include must not leak" #end\n'
                     'sphere { 0, FromLocal + FromLib }\n')
    result = load_scene(scene, library_paths=[lib])
    assert result.objects[0].radius == 7.0


def test_include_not_found_names_the_file(tmp_path):
    scene = tmp_path / "scene.pov"
    scene.write_text('\n  #include "missing.inc"\n')
    with pytest.raises(SceneError) as e:
        load_scene(scene)
    assert e.value.line == 2 and e.value.column == 4
    assert e.value.message == "cannot find include file 'missing.inc'"


@pytest.mark.skipif(not POVRAY_INCLUDE_DIRS, reason="POV-Ray's include files are not installed")
def test_colors_inc_from_povray():
    d = declared('#include "colors.inc"\n#declare V = version;\n'
                 '#declare H = CHSV2RGB(<120, 1, 1>);\n')
    assert d["Red"] == (1, 0, 0, 0, 0) and d["Clear"] == (1, 1, 1, 1, 0)
    assert d["V"] == 3.7                       # colors.inc restores the version it found
    assert tuple(d["H"])[:3] == pytest.approx((0, 1, 0))


def test_debug_and_warning_go_to_stderr(capsys):
    parse_text('#debug concat("value=", str(2, 0, 1), "\\n")\n#warning "careful"\n', "w.pov")
    err = capsys.readouterr().err
    assert "value=2.0\n" in err and "w.pov:2:2: warning: careful" in err


def test_command_line_declares(tmp_path):
    scene = tmp_path / "s.pov"
    scene.write_text("sphere { 0, Size }")
    assert load_scene(scene, declares={"Size": 3}).objects[0].radius == 3.0


def test_ten_thousand_iterations_each_place_an_object():
    # (how fast is the benchmark's business: povc bench, scenes/bench)
    scene = parse_text("""
        #declare I = 0;
        #while (I < 10000)
          #declare R = I / 10000;
          sphere { <I, 0, 0>, R + 0.1 }
          #declare I = I + 1;
        #end
    """)
    assert len(scene.objects) == 10000


def test_an_endless_loop_stops_at_the_limit_the_user_can_raise(tmp_path):
    """#while (1) stops with its place and the option that raises the limit; a loop under it runs."""
    scene = tmp_path / "loop.pov"
    scene.write_text("#declare I = 0;\n#while (1)\n  #declare I = I + 1;\n#end\n")
    with pytest.raises(SceneError) as e:
        load_scene(scene, max_loop_iterations=500)
    assert str(e.value).startswith(f"{scene}:2:2: #while has gone round 500 times")
    assert "Max_Loop_Iterations=N" in str(e.value)
    with pytest.raises(SceneError, match="#for has gone round 50 times"):
        parse_text("#for (I, 0, 1e9) #end", max_loop_iterations=50)
    assert len(parse_text("#for (I, 1, 40) sphere { 0, I } #end", max_loop_iterations=40).objects) == 40
    assert parse_options(["Max_Loop_Iterations=1000"]).max_loop_iterations == 1000


def test_an_include_is_looked_up_in_the_scenes_folder_not_the_including_files(tmp_path):
    """POV-Ray searches the folder it runs in and its library paths, never the including file's
    folder: sub/a.inc's #include "b.inc" reads the scene's b.inc (and fails where only sub/ has one)."""
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "a.inc").write_text('#include "b.inc"\n')
    (tmp_path / "sub" / "b.inc").write_text("#declare B = 1;\n")
    (tmp_path / "b.inc").write_text("#declare B = 2;\n")
    scene = tmp_path / "s.pov"
    scene.write_text('#version 3.7;\n#include "sub/a.inc"\n#if (B != 2) #error "the including file\'s b.inc" #end\n')
    load_scene(str(scene))
    (tmp_path / "b.inc").unlink()
    with pytest.raises(SceneError, match="cannot find include file 'b.inc'"):
        load_scene(str(scene))


DIAGNOSTICS = ('#version 3.7;\n#warning concat("careful ", str(2.5, 0, 2), "!")\n#debug "|dbg\\n"\n'
               '#error concat("stop ", vstr(2, <1,2>, ";", 0, 1))\n')


@pytest.mark.povray
def test_warning_and_error_texts_are_povrays(povray, tmp_path, capsys):
    """#warning and #error print the text POV-Ray prints (its own frame: "File 'x' line 2: Parse
    Warning: ..."; povc's: FILE:LINE:COL), and #error stops the parse at its line."""
    scene = tmp_path / "diagnostics.pov"
    scene.write_text(DIAGNOSTICS)
    proc = subprocess.run([povray.exe, "-D", "+W8", "+H8", "-F", scene.name], cwd=tmp_path,
                          capture_output=True, text=True, errors="replace", timeout=120)   # warnings shown
    log = re.sub(r"\s*\n\s*", " ", proc.stdout + proc.stderr)
    assert "line 2: Parse Warning: careful 2.50!" in log
    assert "line 4: Parse Error: Parse halted by #error directive: stop 1.0;2.0" in log
    with pytest.raises(SceneError) as e:
        parse_text(DIAGNOSTICS, "d.pov")
    assert (e.value.line, e.value.message) == (4, "stop 1.0;2.0")
    assert "d.pov:2:2: warning: careful 2.50!" in capsys.readouterr().err
