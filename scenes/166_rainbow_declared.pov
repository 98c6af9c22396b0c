// A declared rainbow placed three times: rainbow { R ... } starts from a copy of R as POV-Ray keeps
// it (Parse_Rainbow: its angle already the inner edge in radians, its width in radians, converted
// again at the end), so a copy given its angle and width again is R moved, and one given neither
// keeps R's numbers read as degrees: a thin ring near its centre.  Each copy has a colour_map of
// its own: POV-Ray 3.7's copy shares R's map and frees it twice at the end (it crashes on exit).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -10> look_at <0, 3, 0> angle 80 }
light_source { <-30, 40, -40> color rgb 1 }
background { color rgb <0.25, 0.45, 0.8> }
#declare Bow = rainbow {
  angle 30 width 6 distance 1e7 direction <0.15, -0.2, 1> arc_angle 150 falloff_angle 90
  colour_map { [0 rgbf <0.8, 0.3, 1.0, 0.9>] [1 rgbf <1.0, 0.2, 0.1, 0.6>] }
}
rainbow { Bow angle 30 width 6
  colour_map {
    [0.00 rgbf <0.8, 0.3, 1.0, 0.9>] [0.3 rgbf <0.2, 0.4, 1.0, 0.4>]
    [0.6 rgbf <0.2, 1.0, 0.3, 0.4>] [1.00 rgbf <1.0, 0.2, 0.1, 0.6>]
  }
}
rainbow { Bow angle 18 width 4 up <0.3, 1, 0> colour_map { [0 rgbf <0.2, 1, 1, 0.5>] [1 rgbf <1, 0.3, 1, 0.5>] } }
rainbow { Bow direction <-0.25, -0.1, 1> colour_map { [0 rgbf <1, 1, 0.2, 0.3>] [1 rgbf <1, 0.4, 0.1, 0.3>] } }
rainbow { Bow angle 1.2 width 1.5 direction <-0.25, -0.1, 1>
  colour_map { [0 rgbf <1, 1, 0.2, 0.3>] [1 rgbf <1, 0.4, 0.1, 0.3>] } }
plane { y, 0 pigment { checker rgb <0.2, 0.5, 0.2>, rgb <0.6, 0.7, 0.3> scale 2 } }
sphere { <2, 1, 3>, 1 pigment { rgb <0.9, 0.4, 0.2> } finish { phong 0.5 } }
