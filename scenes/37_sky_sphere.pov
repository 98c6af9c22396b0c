// sky_sphere: layered pigments on the infinitely distant sphere, seen directly and in reflections.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 1.5, 0> angle 70 }
light_source { <4, 6, -5> color rgb 1 }
sky_sphere {
  pigment { gradient y color_map { [0 rgb <1, 0.8, 0.6>] [0.4 rgb <0.3, 0.5, 0.9>] [1 rgb <0.05, 0.1, 0.4>] } }
  pigment { bozo turbulence 0.6 color_map { [0.5 rgbt <1, 1, 1, 1>] [0.8 rgbt <1, 1, 1, 0.2>] } scale <0.6, 0.15, 0.6> }
  rotate x * 5
}
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.3 } finish { reflection 0.3 } }
sphere { <0, 1, 0>, 1 pigment { color rgb 0.9 } finish { reflection 0.6 } }
