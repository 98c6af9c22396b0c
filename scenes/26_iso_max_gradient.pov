// A too-low max_gradient (1.6 for a gradient of about 3.5): the root search skips parts of the surface (holes) and warns.
// povc: warn-pct=99.5 reason="where max_gradient is too low, a few pixels at the holes' edges differ from POV-Ray (its per-thread root cache)"
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -4.5> look_at <0, 0, 0> angle 45 }
light_source { <-4, 7, -5> color rgb 1 }
plane { y, -1.3 pigment { color rgb 0.75 } }
isosurface {
  // the true gradient reaches about 4 here
  function { (sqrt(x*x + y*y + z*z) - 1) * 2 + 0.3 * sin(6*x) * sin(6*y) * sin(6*z) }
  contained_by { box { -1.2, 1.2 } }
  accuracy 0.002
  max_gradient 1.6
  pigment { color rgb <0.4, 0.8, 0.5> } finish { phong 0.5 }
}
