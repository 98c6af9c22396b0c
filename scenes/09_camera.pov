// The camera: angle, sky, up/right lengths and a transform on the camera.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera {
  location <0, 0, -5>
  up y
  right x * image_width / image_height
  sky <0.2, 1, 0>
  angle 50
  look_at <0.5, 0.3, 0>
  rotate <10, -15, 0>
}
light_source { <-4, 5, -6> color rgb 1 }
plane { z, 3 pigment { checker color rgb 0.9 color rgb 0.5 } }
sphere { <0, 0, 0>, 1 pigment { color rgb <0.9, 0.5, 0.1> } }
box { <1.5, -1, -0.5>, <2.5, 0, 0.5> pigment { color rgb <0.2, 0.5, 0.9> } }
