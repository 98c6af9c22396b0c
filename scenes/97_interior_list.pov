// POV-Ray's list of interiors per ray: the camera inside a glass sphere, a glass ball holding a
// ball of another ior (nested), and two lenses of different iors overlapping.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 12 }
camera { location <0.4, 1.2, -4> look_at <0, 0.4, 0> }
light_source { <4, 6, -5> color rgb 1 }
plane { y, -1 pigment { checker color rgb 0.9 color rgb 0.2 } }
plane { z, 5 pigment { checker color rgb <1, 0.5, 0.3> color rgb <0.2, 0.3, 0.8> scale 0.7 } }
// the room of glass the camera is in
sphere { <0, 0.5, -3.2>, 1.6 pigment { color rgbf <1, 1, 1, 0.97> } interior { ior 1.15 } }
// nested: a ball of ior 1.6 holding one of ior 1.0 and one of ior 2.0
sphere { <-1.3, 0, 0.5>, 0.95 pigment { color rgbf <1, 0.95, 0.9, 0.95> } interior { ior 1.6 } }
sphere { <-1.5, 0.1, 0.3>, 0.4 pigment { color rgbf <0.9, 1, 1, 0.95> } interior { ior 1.0 } }
sphere { <-0.9, -0.2, 0.2>, 0.3 pigment { color rgbf <1, 1, 0.8, 0.95> } interior { ior 2.0 } }
// overlapping: two lenses, ior 1.3 and 1.7
sphere { <0.9, 0.1, 0.4>, 0.8 pigment { color rgbf <0.9, 1, 0.9, 0.95> } interior { ior 1.3 } }
sphere { <1.6, 0.2, 0.6>, 0.7 pigment { color rgbf <0.9, 0.9, 1, 0.95> } interior { ior 1.7 } }
