"""The language at its edges, against POV-Ray 3.7: built-ins at odd arguments (32-bit integer
casts, str()'s %g fallback, vstr()'s 2 to 5 components, acos/asin clamped and vnormalize(0)
given with a warning, C's ceil/floor keeping -0, rand()/seed() of any float),
#switch fall-through, #for steps, #undef of macros, #local across nested includes, #version in
hundredths and splines outside their points; then what POV-Ray refuses, at its place."""

import pytest

from debug_output import povc_lines, povray_lines, povray_log, write_scene
from sdl import SceneError, parse_text

INCLUDE_OUTER = """#local L = 1;
#declare G1 = L;
#include "edges_inner.inc"
#declare G3 = L;
"""
INCLUDE_INNER = """#local L = 2;
#declare G2 = L;
#ifdef (Outer) #declare SeenOuter = 1; #end
"""

ACCEPTED = r'''#version 3.7;
#macro P(S) #debug concat("|", S, "\n") #end
#macro F(V) P(str(V, 0, 0)) #end
F(int(1e10)) F(int(-3e9)) F(int(-2.5)) F(div(1e10, 1)) F(div(1, 0)) F(div(-7, 2)) F(mod(-7, 3))
F(bitwise_and(2147483647 * 4, 255)) F(bitwise_or(1e10, 0)) F(bitwise_or(2147483648, 0))
F(bitwise_or(-2147483649, 0)) F(bitwise_and(-1, 255)) F(bitwise_xor(-5.7, 0))
P(str(1e300, 0, 0)) P(str(-1e300, 0, 3)) P(str(1e252, 0, 2)) P(str(5, 300, 0)) P(str(3.14159, -8, 2))
P(vstr(1.9, <1, 2, 3>, ",", 0, 0)) P(vstr(0, <1, 2, 3>, ",", 0, 0)) P(vstr(-3, 1, ",", 0, 0))
P(vstr(7, <1, 2, 3>, ",", 0, 0))
P(substr("hello", 0, 0)) P(substr("hello", 6, 0)) F(asc(chr(300))) F(strlen(chr(65535)))
P(str(acos(2), 0, 3)) P(str(asin(-2), 0, 3)) P(vstr(3, vnormalize(<0, 0, 0>), ",", 0, 3))
P(str(ceil(-0.5), 0, 1)) P(str(rand(seed(1e10)), 0, 6))
#declare R = seed(5);
P(str(rand(R + 0.5), 0, 6))
F(file_exists("")) F(file_exists("sub")) F(file_exists("nothere"))
#declare A = array[2][3];
F(dimension_size(A, 0)) F(dimension_size(A, 2)) F(dimension_size(A, 3))
#macro Sw(V)
  #switch (V)
    #case (1) P("c1")
    #case (2) P("c2") #break
    #range (3, 5) P("r35")
    #case (4) P("c4")
    #else P("else")
  #end
#end
Sw(1) Sw(2) Sw(3) Sw(4) Sw(6) Sw(0.9999999999999)
#switch (2) #case (1) P("c1") #else P("e") #case (2) P("c2") #end
#switch (2) #range (3, 1) P("r") #else P("e") #end
#for (I, 3, 1, -1) F(I) #end
#for (I, 1, 3, -1) P("never") #end
#for (I, 1.5, 3.2) P(str(I, 0, 1)) #end
#macro M() P("m") #end M() #undef M
#ifdef (M) P("M defined") #else P("M undefined") #end
#declare Outer = 1;
#declare L = 99;
#include "edges_outer.inc"
F(G1) F(G2) F(G3) F(L) F(SeenOuter)
#version 3.654;
P(str(version, 0, 4))
#version 3.7;
#declare Q = spline { quadratic_spline 0, <1, 2> 1, 3, 2, <1, 2, 3, 4> }
#declare N = spline { natural_spline 0, <0, 0, 0> 1, <1, 2, 0> }
#declare C = spline { cubic_spline -1, <0, 0, 0> 0.5, <1, 2, 0> 0.7, <3, 1, 1> 4, <2, 2, 2> }
#macro V(S, T) P(concat(str(T, 0, 2), " ", vstr(5, S(T), ",", 0, 4))) #end
V(Q, -1) V(Q, 0.5) V(Q, 2.5) V(N, -1) V(N, 0.5) V(N, 3) V(C, -2) V(C, 0.6) V(C, 5)
'''


def test_edges_match_povray_line_by_line(povray, tmp_path):
    (tmp_path / "edges_outer.inc").write_text(INCLUDE_OUTER)
    (tmp_path / "edges_inner.inc").write_text(INCLUDE_INNER)
    (tmp_path / "sub").mkdir()              # a folder "exists" for POV-Ray
    scene = write_scene(tmp_path, "edges.pov", ACCEPTED)
    expected = povray_lines(povray, scene)
    assert len(expected) == 75
    assert povc_lines(scene) == expected


def test_acos_beyond_its_domain_warns_where_it_is_called(capsys):
    parse_text('#version 3.7;\n#declare A = 1 + acos(2);\n#declare V = vnormalize(0);\n', "t.pov")
    err = capsys.readouterr().err
    assert "t.pov:2:18: warning: Domain error in acos." in err
    assert "t.pov:3:14: warning: Normalizing zero-length vector." in err


REFUSED = [
    ("#declare X = pow(0, 0);", 14, "Domain error."),
    ("#declare X = atan2(1e-11, 0);", 14, "Domain error in atan2!"),
    ("#declare S = chr(65536);", 14, "Value 65536 cannot be used in chr(...)."),
    ("#declare X = dimension_size(array[2], 1);", 29, "Expected 'array identifier', array found"),
    ("#switch (1) #else #end", 14, "Mis-matched '#else'."),
    ("#switch (1) #end", 14, "Mis-matched '#end'."),
    ("#switch (1) sphere { 0, 1 } #case (1) #end", 13, "#switch not followed by #case or #range."),
    ("#version 3.71;", 10, "Your scene file requires POV-Ray version 3.71 or later!"),
    ("#version 3.0; #macro M() #end", 16, "Macros require #version 3.1 or later but #version 3.00 is set."),
]


@pytest.mark.parametrize("line, column, message", REFUSED, ids=[r[0] for r in REFUSED])
def test_what_povray_refuses_is_refused_at_its_place(povray, tmp_path, line, column, message):
    text = "#version 3.7;\n\n" + line + "\n"
    scene = write_scene(tmp_path, "refused.pov", text)
    log = povray_log(povray, scene)
    assert "line 3: Parse Error" in log
    with pytest.raises(SceneError) as e:
        parse_text(text, "t.pov")
    assert (e.value.line, e.value.column) == (3, column) and e.value.message.startswith(message), e.value
