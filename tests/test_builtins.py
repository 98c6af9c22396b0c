"""Expression built-ins, strings and language odds and ends, compared with POV-Ray 3.7's #debug
output line by line (math, bitwise, strings, str/vstr formatting, vturbulence, datetime, arrays of
several dimensions, #switch/#range, #for, #undef, #version, macros' #local, rand's sequence)."""
import time

import pytest

from debug_output import povc_lines, povray_lines, write_scene
from sdl import SceneError, parse_text
from sdl.loader import parse_declarations

SCENE = r'''#version 3.7;
#macro P(S) #debug concat("|", S, "\n") #end
#macro F(N, V) P(concat(N, " ", str(V, 0, 10))) #end
F("abs", abs(-2.5))
F("acos", acos(0.3))
F("acosh", acosh(2))
F("asc", asc("A"))
F("asin", asin(0.3))
F("asinh", asinh(2))
F("atan", atan(2))
F("atan2", atan2(1, -2))
F("atanh", atanh(0.5))
F("band", bitwise_and(12, 10))
F("bor", bitwise_or(12, 10))
F("bxor", bitwise_xor(12, 10))
F("ceil", ceil(-2.5))
F("cosh", cosh(1))
F("degrees", degrees(1))
F("div", div(-7, 2))
F("exp", exp(1.5))
F("floor", floor(-2.5))
F("int", int(-2.5))
F("ln", ln(3))
F("log", log(3))
F("max", max(1, 5, 3))
F("min", min(4, 2, 3))
F("mod", mod(-7, 3))
F("pow", pow(2, 0.5))
F("radians", radians(90))
F("select3", select(-1, 2, 3))
F("select4", select(0, 2, 3, 4))
F("sqrt", sqrt(2))
F("strcmp", strcmp("abc", "abd"))
F("strcmp2", strcmp("b", "abd"))
F("strlen", strlen("hello"))
F("val", val("3.25e1x"))
F("vdot", vdot(<1,2,3>, <4,5,6>))
F("vlength", vlength(<1,2,2>))
#declare S = seed(42);
F("rand", rand(S))
F("rand", rand(S))
P(vstr(3, vcross(<1,2,3>, <4,5,6>), ",", 0, 6))
P(vstr(3, vnormalize(<1,2,3>), ",", 0, 6))
P(vstr(3, vrotate(<1,2,3>, <30,40,50>), ",", 0, 6))
P(vstr(3, vaxis_rotate(<1,2,3>, <1,1,0>, 33), ",", 0, 6))
P(vstr(3, vturbulence(2, 0.5, 6, <1,2,3>), ",", 0, 6))
P(chr(65))
P(concat("a", "b", "c"))
P(str(3.14159, 8, 2))
P(str(3.14159, -8, 2))
P(str(3.14159, 0, -1))
P(str(42, 0, 0))
P(strlwr("HeLLo"))
P(strupr("HeLLo"))
P(substr("abcdefg", 2, 3))
P(vstr(2, <1,2,3>, "; ", 5, 1))
P(vstr(5, <1,2,3>, " ", 0, 2))
P(vstr(4, <.1,.2,.3,.4,.5>, " ", 0, 2))
#declare A = array[2][3] { {1,2,3}, {4,5,6} }
F("dims", dimensions(A))
F("dsize", dimension_size(A, 2))
F("A", A[1][2])
F("defined", defined(A))
F("defined2", defined(Nope))
F("file_exists", file_exists("builtins.pov"))
F("file_exists", file_exists("nope.pov"))
F("version", version)
F("sel", select(1, 2, 3))
P(datetime(0))
P(datetime(0, "%Y-%m-%d"))
F("int", int(-0.5)) F("mod", mod(7.5, 2)) F("div", div(7, -2)) F("band", bitwise_and(-1, 255))
F("bxor", bitwise_xor(5, 3, 1)) F("bor3", bitwise_or(1, 2, 4))
P(str(1/3, -10, 4)) P(str(-1/3, 0, 3)) P(str(123456789, 0, -1)) P(str(2.5, 0, 0)) P(str(3.5, 0, 0))
P(str(-0.0001, 3, 2)) P(str(1e10, 0, 2)) P(str(1/3, 12, 0))
F("asc0", asc("")) F("val", val("abc")) F("val2", val("  -12.5e-1rest")) F("val3", val(".5"))
F("eq", (3 = 3.00000000001)) F("ne", (3 != 3.0000001)) F("lt", (1 < 1.00000000001))
F("degpi", degrees(pi)) F("sel", select(-0.0000001, 1, 2))
#declare A = array[2][2] { {1, 2}, {3, 4} }
#declare B = A;
#declare B[0][0] = 9;
F("copy", A[0][0]) F("copy2", B[0][0])
#declare C = array[2][3][4];
F("dimC", dimensions(C)) F("ds1", dimension_size(C, 1)) F("ds3", dimension_size(C, 3))
#ifdef (C[1][2][3]) P("yes") #else P("no") #end
#declare C[1][2][3] = <1, 2, 3>;
P(vstr(3, C[1][2][3], " ", 0, 1))
#version 3.5;
F("v35", version)
#version 3.7;
F("v37", version)
#macro M(X) #local Y = X * 2; Y #end
#declare Z = M(3);
F("mac", Z) #ifdef (Y) P("leak") #else P("noleak") #end
F("strlen", strlen(str(pi, 0, 5)))
P(concat(substr("hello", 1, 1), substr("hello", 5, 1)))
P(strupr(concat("a", chr(98))))
F("rnd", rand(seed(0)))
#declare S = seed(-5); F("rndneg", rand(S))
#declare S2 = seed(123456789.7); F("rndbig", rand(S2)) F("rndbig2", rand(S2))
F("exp", exp(-1)) F("ln", ln(exp(2))) F("logn", log(1000))

F("atan2", atan2(0, -1)) F("acos", acos(-1))
F("vlen", vlength(<1, 1>))
P(vstr(3, vnormalize(<0, 3, 4>), ",", 0, 4))
P(vstr(3, <1,2,3> * <2,2,2> / 4 - 1, ",", 0, 4))
P(vstr(3, -<1,2,3>, ",", 0, 4))
F("strcmp3", strcmp("a", "c")) F("strcmp4", strcmp("abc", "ab")) F("strcmp5", strcmp("A", "a"))
F("strcmp6", strcmp("", "z")) F("strcmp7", strcmp("same", "same"))
F("valhex", val("0x10")) F("valhex2", val(" -0x1.8p1z")) F("valdash", val("-")) F("vale", val("1e3"))
'''


def test_builtins_match_povray_line_by_line(povray, tmp_path):
    scene = write_scene(tmp_path, "builtins.pov", SCENE)
    extra = [f"+L{povray.include_dir}"] if povray.include_dir else []
    expected = povray_lines(povray, scene, *extra)
    assert len(expected) > 100
    assert povc_lines(scene) == expected


def test_now_is_days_since_2000_and_datetime_formats_it():
    d = parse_declarations('#declare N = now;\n#declare S = datetime(N, "%Y");\n'
                           '#declare Z = datetime(0);\n#declare H = datetime(1.5 + 1 / 86400, "%d %H:%M:%S");')
    assert d["N"] == pytest.approx(time.time() / 86400 - 10957, abs=1e-3)
    assert d["S"] == time.strftime("%Y", time.gmtime())
    assert d["Z"] == "2000-01-01 00:00:00Z" and d["H"] == "02 12:00:01"


def test_vturbulence_clamps_octaves():
    d = parse_declarations("#declare A = vturbulence(2, 0.5, 0, <1, 2, 3>);\n"
                           "#declare B = vturbulence(2, 0.5, 1, <1, 2, 3>);\n"
                           "#declare C = vturbulence(2, 0.5, 30, <1, 2, 3>);\n"
                           "#declare D = vturbulence(2, 0.5, 10, <1, 2, 3>);")
    assert d["A"] == d["B"] and d["C"] == d["D"] and d["A"] != d["D"]


@pytest.mark.parametrize("src, message", [
    ('#declare S = datetime(0, "");', "Empty format string."),
    ("#declare V = vturbulence(2, 0.5, 6);", "vturbulence() takes 4 arguments"),
])
def test_bad_builtin_calls(src, message):
    with pytest.raises(SceneError) as e:
        parse_text(src, "t.pov")
    assert message in str(e.value) and str(e.value).startswith("t.pov:1:")
