// Rainbows: two arcs about one antisolar direction (the outer one cut short by arc_angle and
// thinning out from falloff_angle), a tilted up vector, seen over the sky, over distant and near
// objects (their distance lets them show through), in a mirror, through glass (rays inside a solid
// object see none) and under a thin fog (rainbows come before the fog).
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }
camera { location <0, 3, -12> look_at <0, 5, 0> angle 75 }
light_source { <-30, 40, -40> color rgb 1 }
background { color rgb <0.25, 0.45, 0.8> }

rainbow {
  angle 24 width 6 distance 60 direction <0.1, -0.1, 1>
  colour_map {
    [0.00 rgbf <0.8, 0.3, 1.0, 1.0>] [0.15 rgbf <0.6, 0.3, 1.0, 0.6>] [0.35 rgbf <0.2, 0.4, 1.0, 0.5>]
    [0.55 rgbf <0.2, 1.0, 0.3, 0.5>] [0.75 rgbf <1.0, 0.9, 0.2, 0.5>] [0.95 rgbf <1.0, 0.2, 0.1, 0.7>]
  }
}
rainbow {
  angle 33 width 4 distance 1e7 direction <0.1, -0.1, 1> up <0.2, 1, 0>
  arc_angle 120 falloff_angle 60
  colour_map { [0.0 rgbft <1, 0.3, 0.2, 0.6, 0.2>] [0.5 rgbft <0.3, 1, 0.3, 0.3, 0.1>] [1.0 rgbft <0.4, 0.3, 1, 0.8, 0.3>] }
}
fog { distance 400 color rgbf <0.8, 0.85, 0.9, 0.3> }

plane { y, 0 pigment { checker rgb <0.2, 0.5, 0.2>, rgb <0.6, 0.7, 0.3> scale 2 } finish { reflection 0.25 } }
box { <-30, 0, 40>, <30, 14, 42> pigment { rgb <0.6, 0.5, 0.45> } }
sphere { <-4, 3.5, 2>, 2.2 pigment { rgbf <0.95, 0.95, 1, 0.9> } interior { ior 1.4 } }
box { <2.5, 0, 0>, <5.5, 9, 0.3> rotate y * -25 pigment { rgb 0.1 } finish { reflection 0.85 ambient 0 diffuse 0.1 } }
sphere { <0.5, 1.2, -4>, 1.2 pigment { rgb <0.9, 0.4, 0.2> } finish { phong 0.6 } }
