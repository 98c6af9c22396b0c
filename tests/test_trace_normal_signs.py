"""trace()'s normal printed as POV-Ray prints it, zeros' signs included: on cones and cylinders
POV-Ray's normal goes through the cone's own frame (sdl/compiler/cone_frames.py), whose cos(90°)
residue and signed zeros str() shows as "-0.000000", with each rotate, scale, matrix and transform
statement composed into it as written (in a rotated union, and on copies placed twice); other
shapes already agree.  Compared with
POV-Ray's #debug text in one run."""
from debug_output import povc_lines, povray_lines, write_scene

SCENE = r'''#version 3.7;
#declare N = <0, 0, 0>;
#macro T(Obj, S, D, Name)
  #local P = trace(Obj, S, D, N);
  #debug concat("|", Name, " ", vstr(3, P, ",", 0, 6), " ", vstr(3, N, ",", 0, 6), "\n")
#end
#declare Cy = cylinder { -y, y, 1 }
T(Cy, <0, 0, -5>, z, "side") T(Cy, <0, 5, 0>, -y, "top") T(Cy, <0, -5, 0>, y, "bottom")
T(Cy, <5, 0, 0>, -x, "+x") T(Cy, <0, 0, 5>, -z, "+z")
T(cylinder { -x, x, 1 }, <0, 0, -5>, z, "x side") T(cylinder { -x, x, 1 }, <0, 5, 0>, -y, "x top")
T(cylinder { -x, x, 1 }, <5, 0, 0>, -x, "x cap")
T(cylinder { -z, z, 1 }, <0, 5, 0>, -y, "z side") T(cylinder { -z, z, 1 }, <0, 0, -5>, z, "z cap")
T(cylinder { z, -z, 1 }, <0, 0, -5>, z, "z reversed cap")
T(cylinder { <0, 0, 0>, <1, 1, 0>, 0.5 }, <0, 0, -5>, z, "diagonal")
T(cylinder { -y, y, 1 inverse }, <0, 0, -5>, z, "inverse")
T(union { cylinder { -y, y, 1 } sphere { 3*x, 1 } }, <0, 5, 0>, -y, "in a union")
T(cone { -y, 1, y, 0.5 }, <0, 5, 0>, -y, "cone cap") T(cone { -y, 1, y, 0.5 }, <0, -5, 0>, y, "cone base")
T(cone { -y, 1, y, 0 }, <0, 0, -5>, z, "cone side") T(cone { -y, 0.5, y, 1 }, <0, 0, -5>, z, "cone widening")
T(cone { -x, 1, x, 0.5 }, <0, 5, 0>, -y, "cone x")
T(box { -1, 1 rotate 90*y }, <-5, 0, 0>, x, "box") T(plane { -z, 1 }, <0, 0, -5>, z, "plane")
T(object { Cy translate <0.1, 0, 0> translate <0.2, 0, 0> }, <0.3, 0, -5>, z, "translated twice")
T(union { object { Cy translate x } sphere { -3*x, 0.5 } translate 0.3*y }, <1, 5, 0>, -y, "union moved")
T(cylinder { -y, y, 1 translate <0.25, -1, 3> }, <0.25, -1, -5>, z, "translated side")
T(cone { <1, 0, 0>, 1, <1, 2, 0>, 0.3 translate -x }, <0.3, 5, 0>, -y, "cone translated")
T(cylinder { <0, 0, 0>, <1, 2, 3>, 0.5 }, <3, 5, 8>, <-1, -2, -3>, "oblique cap")
T(cylinder { -y, y, 1 open }, <0, 0, 0>, z, "open, from inside")
T(cone { -y, 1, y, 0.5 }, <0, 0, 0>, -y, "cone base from inside")
T(cone { <1, 2, 3>, 0.2, <-2, 0.5, 1>, 0.9 }, <0, 0, -5>, <-0.05, 0.25, 1>, "general cone")
#declare Tr = transform { rotate 30*z scale <1, 2, 1> }
T(object { Cy rotate 90*x }, <0, -5, 0>, y, "rotated x side") T(object { Cy rotate 90*z }, <0, 5, 0>, -y, "rotated z side")
T(object { Cy rotate 90*z }, <5, 0, 0>, -x, "rotated z cap") T(object { Cy rotate <30, 45, 60> }, <0, 0, -5>, z, "rotated xyz")
T(cylinder { -x, x, 1 rotate 90*y }, <0, 5, 0>, -y, "x rotated y") T(cylinder { -y, y, 1 scale <2, 1, 3> }, <0, 0, -5>, z, "scaled side")
T(cylinder { -y, y, 1 scale <2, 1, 3> }, <0, 5, 0>, -y, "scaled cap") T(cone { -y, 1, y, 0.5 rotate 90*x }, <0, 0, -5>, z, "cone rotated cap")
T(cone { -y, 1, y, 0 rotate 45*y scale 2 }, <0, 0, -5>, z, "cone rotated scaled")
T(object { Cy matrix <1, 0, 0, 0.5, 1, 0, 0, 0, 1, 0, 0, 0> }, <0, 0, -5>, z, "matrix sheared")
T(object { Cy matrix <0, 1, 0, -1, 0, 0, 0, 0, 1, 0, 0, 0> }, <0, 5, 0>, -y, "matrix turned")
T(object { Cy transform Tr }, <0, 0, -5>, z, "transform") T(object { Cy transform { Tr inverse } }, <0, 0, -5>, z, "transform inverse")
T(union { object { Cy } sphere { 3*x, 1 } rotate 90*z }, <0, 0, -5>, z, "rotated union side")
T(union { object { Cy } sphere { 3*x, 1 } rotate 90*z }, <5, 0, 0>, -x, "rotated union cap")
T(union { object { Cy rotate 90*x } object { Cy rotate 90*z translate 4*y } }, <0, -5, 0>, y, "placed twice first")
T(union { object { Cy rotate 90*x } object { Cy rotate 90*z translate 4*y } }, <0, 9, 0>, -y, "placed twice second")
T(union { object { Cy rotate 90*x } object { Cy rotate 90*z translate 4*y } }, <5, 4, 0>, -x, "placed twice cap")
'''


def test_trace_normals_print_as_povrays(povray, tmp_path):
    scene = write_scene(tmp_path, "trace_signs.pov", SCENE)
    expected = povray_lines(povray, scene)
    assert len(expected) == 47 and sum("-0.000000" in line for line in expected) >= 20
    assert povc_lines(scene) == expected


SPHERES_AND_EDGES = SCENE.split("#declare Cy", 1)[0] + r'''#declare S = sphere { 0, 1 }
T(object { S matrix <1, 0, 0, 0.5, 1, 0, 0, 0, 1, 0, 0, 0> }, <0, 0, -5>, z, "sheared")
T(object { S matrix <0, 1, 0, -1, 0, 0, 0, 0, 1, 0, 0, 0> }, <0, 5, 0>, -y, "turned")
T(object { S matrix <0, 1, 0, -1, 0, 0, 0, 0, 1, 0, 0, 0> }, <0, 0, -5>, z, "turned z")
T(object { S matrix <1, 0, 0, 0, 0.5, 0, 0, 0, 2, 0.1, 0.2, 0.3> }, <0.1, 0.2, -5>, z, "scaled moved")
T(object { S matrix <0.8, 0.6, 0, -0.6, 0.8, 0, 0, 0, 1, 0, 0, 0> }, <0, 0, -5>, z, "rot")
T(object { S matrix <0.8, 0.6, 0, -0.6, 0.8, 0, 0, 0, 1, 0, 0, 0> }, <0, 5, 0>, -y, "rot y")
T(object { S matrix <0.8, 0.6, 0, -0.6, 0.8, 0, 0, 0, 1, 0, 0, 0> }, <5, 0, 0>, -x, "rot x")
T(object { S rotate 30*z }, <0, 0, -5>, z, "rotate")
T(object { S rotate 90*x }, <0, 5, 0>, -y, "rotate x")
T(object { S rotate <30,45,60> }, <0, 0, -5>, z, "rotate xyz")
T(object { S rotate <30,45,60> }, <0, 5, 0>, -y, "rotate xyz y")
T(object { S scale <1,2,3> rotate <30,45,60> }, <5, 0, 0>, -x, "scale rotate x")
T(sphere { <1,2,3>, 1 rotate <30,45,60> }, <0, 0, -5>, z, "moved rotate")
#declare C = cone { -y, 1, y, 0.5 }
T(object { C matrix <1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0> }, <0.5, 5, 0>, -y, "cone edge id")
T(object { C matrix <0.8, 0.6, 0, -0.6, 0.8, 0, 0, 0, 1, 0, 0, 0> }, <-0.3, 0.4, -5>, z, "cone edge")
T(object { C matrix <2, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0> }, <1, 5, 0>, -y, "cone edge scaled")
T(object { C }, <0.5, 5, 0>, -y, "cone edge plain")
T(object { C scale <2,1,1> }, <1, 5, 0>, -y, "cone edge scale")
T(object { C rotate 90*x }, <0.5, 0, 5>, -z, "cone edge rot")
'''


def test_sphere_points_and_cone_cap_edges_print_as_povrays(povray, tmp_path):
    scene = write_scene(tmp_path, "trace_spheres.pov", SPHERES_AND_EDGES)
    expected = povray_lines(povray, scene)
    assert len(expected) == 19
    points = [line.split(" ")[-2] for line in expected]
    assert sum("-0.000000" in p for p in points) >= 2        # the ellipsoid's rounding residue
    assert sum(line.endswith(" 0.000000,1.000000,-0.000000") for line in expected) >= 4   # the caps' normal
    assert povc_lines(scene) == expected
