// A quaternion Julia set (sqr) sliced at w = 0, lit from two sides.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -3.2> look_at <0, 0, 0> angle 45 }
light_source { <-3, 5, -4> color rgb 1 }
light_source { <4, 2, -3> color rgb 0.35 shadowless }
background { color rgb <0.2, 0.25, 0.35> }
julia_fractal {
  <-0.083, 0.0, -0.83, -0.025>
  quaternion sqr
  max_iteration 8
  precision 15
  pigment { color rgb <0.9, 0.6, 0.3> }
  finish { phong 0.5 }
  rotate y * 30
}
plane { y, -1.2 pigment { color rgb 0.6 } }
