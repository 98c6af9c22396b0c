"""trace() and inside() on every kind of shape povc has, against POV-Ray 3.7's #debug output line by
line: each shape answers inside() by its own POV-Ray test (a blob's field, a lathe's and a prism's
profile, a height field's triangles, a mesh along its inside_vector: ``tracer/shape_inside.py``)."""
from debug_output import povc_lines, povray_lines, write_scene

# the lines stay short: POV-Ray wraps #debug output at 80 columns
SCENE = r'''#version 3.7;
#macro P(S) #debug concat("|", S, "\n") #end
#macro V(X) vstr(3, X, ",", 0, 4) #end
#macro Probe(Name, Obj)
  #local K = 0;
  #while (K < 5)
    #local Start = <0.3*K - 0.8, 0.17*K - 0.4, -6>;
    #local Dir = <0.5*sin(K*1.3+0.2), 0.45*cos(K*1.7), 0> - Start;
    #local N = <0,0,0>;
    #local Hit = trace(Obj, Start, Dir, N);
    P(concat(Name, " t", str(K,0,0), " ", V(Hit), " ", V(N)))
    #local K = K + 1;
  #end
  #local K = 0;
  #local In = "";
  #while (K < 24)
    #local Pt = <mod(K*0.37, 1.9) - 0.95, mod(K*0.61, 1.8) - 0.9, mod(K*0.29, 1.7) - 0.85>;
    #local In = concat(In, str(inside(Obj, Pt), 0, 0));
    #local K = K + 1;
  #end
  P(concat(Name, " in ", In))
#end
Probe("blob", blob { threshold 0.5 sphere { 0, 1, 1 } sphere { <0.6,0.3,0>, 0.8, 1 } cylinder { -x, x, 0.4, 1 } })
Probe("lathe", lathe { linear_spline 4, <0.2,-1>, <1,-0.5>, <0.6,0.5>, <0.2,1> })
Probe("lathe3", lathe { cubic_spline 6, <0,-1.2>, <0.2,-1>, <1,-0.5>, <0.6,0.5>, <0.2,1>, <0,1.2> })
Probe("sor", sor { 5, <0,-1.2>, <0.5,-1>, <0.9,0>, <0.4,1>, <0.1,1.3> })
Probe("prism", prism { linear_sweep linear_spline -1, 1, 4, <-1,-1>, <1,-0.5>, <0.2,1>, <-1,-1> rotate -90*x })
Probe("conic", prism { conic_sweep linear_spline 0.2, 1, 4, <-1,-1>, <1,-0.5>, <0.2,1>, <-1,-1>
                        rotate -90*x translate -0.5*z })
Probe("mesh", mesh { triangle { <-1,-1,0>, <1,-1,0>, <0,1,0.5> } triangle { <-1,-1,0>, <0,1,0.5>, <-1,1,-1> }
                     inside_vector z })
Probe("mesh_turned", mesh { triangle { <-1,-1,0>, <1,-1,0>, <0,1,0.5> } triangle { <-1,-1,0>, <0,1,0.5>, <-1,1,-1> }
                            inside_vector z rotate 30*y })
Probe("hf", height_field { function 12, 12 { 0.5 + 0.4*sin(x*5)*cos(y*4) } water_level 0.2
                           translate <-0.5,-0.5,-0.5> scale 2 })
Probe("iso", isosurface { function { x*x + y*y*2 + z*z - 1 } contained_by { box { -2, 2 } } max_gradient 5 })
Probe("julia", julia_fractal { <-0.083,0.0,-0.83,-0.025> quaternion sqr max_iteration 8 precision 15 })
Probe("csg", difference { blob { threshold 0.5 sphere { 0, 1.2, 1 } } lathe { linear_spline 5, <0.2,-1>,
                          <1,-0.5>, <0.6,0.5>, <0.2,1>, <0.2,-1> scale 0.8 } })
'''


def test_trace_and_inside_of_every_shape_match_povray(povray, tmp_path):
    scene = write_scene(tmp_path, "queries.pov", SCENE)
    expected = povray_lines(povray, scene)
    assert len(expected) == 12 * 6
    assert povc_lines(scene) == expected


TEXT_EXTENTS = r'''#version 3.7;
#macro P(S) #debug concat("|", S, "\n") #end
#macro V(X) vstr(3, X, ",", 0, 5) #end
#macro T(S) #local O = text { ttf "timrom.ttf" S 0.5, 0 } P(concat("[", S, "] ", V(min_extent(O)), " ", V(max_extent(O)))) #end
T("Ab") T("A ") T(" A") T("j") T("Yj") T("A  b")
'''


def test_a_texts_extents_are_its_glyph_headers_boxes_as_povray(povray, tmp_path):
    """POV-Ray bounds each glyph (a space's too) by the font's header box, wider than the outline for
    timrom's b, j and Y."""
    scene = write_scene(tmp_path, "text_extents.pov", TEXT_EXTENTS)
    expected = povray_lines(povray, scene, f"+L{povray.include_dir}")
    assert len(expected) == 6
    assert povc_lines(scene) == expected
