// STRESS: isosurfaces that are hard to root-find. Left: a thin shell,
// | |p| - 1 | - 0.02 (two surfaces 0.04 apart; a coarse search steps over
// both). Middle: creases, |x| + |y| + |z| - 0.9 (an octahedron: the
// gradient jumps across every edge, forward-difference normals straddle
// them). Right: a select() discontinuity -- the function jumps by 0.6 at
// x = 0, so no max_gradient bounds it (`povc check` warns) and the surface
// has a vertical step there.
// EXPECT: no NaN; the shell shows as one clean sphere (its outer skin), no
// holes; the octahedron's faces flat and its edges straight; the step
// appears where the jump crosses zero; the same image as POV-Ray.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -7> look_at <0, 0, 0> angle 55 }
light_source { <-4, 7, -6> color rgb 1 }
background { color rgb <0.1, 0.1, 0.2> }
isosurface {
  function { abs(sqrt(x*x + y*y + z*z) - 1) - 0.02 }
  contained_by { box { -1.1, 1.1 } }
  accuracy 0.001 max_gradient 1.1
  pigment { color rgb <1, 0.5, 0.2> }
  translate -2.4*x
}
isosurface {
  function { abs(x) + abs(y) + abs(z) - 0.9 }
  contained_by { box { -1, 1 } }
  accuracy 0.001 max_gradient 1.8
  pigment { color rgb <0.3, 0.8, 0.4> }
}
isosurface {
  function { y - 0.3 + select(x, 0.3, -0.3) }
  contained_by { box { -0.9, 0.9 } }
  accuracy 0.001 max_gradient 1.1
  pigment { color rgb <0.4, 0.6, 1> }
  translate 2.4*x
}
