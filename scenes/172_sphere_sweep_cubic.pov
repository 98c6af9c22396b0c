// sphere_sweep with cubic_spline (Catmull-Rom): the curve passes through every sphere but the first
// and last, which only steer; its radius grows to a bulb and falls to 0 at the tip; a second sweep
// turned and scaled unevenly, with a gradient pigment.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.4, 0> angle 50 }
light_source { <-5, 9, -6> color rgb 1 }
light_source { <6, 4, -4> color rgb 0.35 }
plane { y, -1 pigment { checker color rgb 0.85 color rgb 0.55 } }

sphere_sweep { cubic_spline 6,
  <-4, -1, 0>, 0.2, <-3, -0.5, 0>, 0.2, <-2, 1, 0>, 0.45, <-1, 0, -0.5>, 0.3, <0, 1.2, 0>, 0,
  <1, 2, 0>, 0.1
  pigment { color rgb <0.95, 0.75, 0.3> } finish { phong 0.7 phong_size 50 } }

sphere_sweep { cubic_spline 5,
  <0, -1, 0>, 0.3, <0.5, -0.5, 0>, 0.3, <1.5, 0.5, 0.5>, 0.4, <2.5, -0.3, 0>, 0.25, <3.5, 0.5, 0>, 0.3
  tolerance 1e-3
  pigment { gradient x color_map { [0 color rgb <0.3, 0.4, 0.95>] [1 color rgb <0.9, 0.3, 0.6>] } scale 2 }
  scale <1, 1.3, 0.8> rotate <0, -25, 15> translate <0.6, 0, 0.5> }
