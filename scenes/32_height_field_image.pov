// A 512x512 height field read from a PNG (hf_test.png, written by tests/test_height_field.py).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 0.75, -0.6> look_at <0.5, 0.1, 0.55> angle 60 }
light_source { <-3, 5, -2> color rgb 1 }
light_source { <3, 2, -3> color rgb 0.3 shadowless }
background { color rgb <0.6, 0.75, 0.95> }
height_field {
  png "hf_test.png"
  smooth
  water_level 0.15
  pigment { color rgb <0.55, 0.5, 0.35> }
  finish { phong 0.2 }
  scale <1, 0.35, 1>
}
plane { y, 0.05 pigment { color rgb <0.2, 0.35, 0.6> } }
