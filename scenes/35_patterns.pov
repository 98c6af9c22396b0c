// Pattern pigments with colour maps: bozo, granite, spotted, wrinkles, onion, gradient, with turbulence.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.6, -5> look_at <0, 0.2, 0> angle 55 }
light_source { <-4, 6, -5> color rgb 1 }
light_source { <5, 3, -4> color rgb 0.4 shadowless }
#declare Sky = color_map { [0 rgb <0.1, 0.2, 0.6>] [0.45 rgb <0.9, 0.9, 0.85>] [1 rgb <0.7, 0.15, 0.1>] }
plane { y, -1
  pigment { gradient x colour_map { [0 rgb 0.9] [0.5 rgb 0.9] [0.5 rgb 0.3] [1 rgb 0.3] }
            turbulence 0.2 frequency 2 phase 0.25 scale 1.4 }
}
sphere { <-1.6, 0, 0>, 0.8 pigment { bozo color_map { Sky } scale 0.35 } finish { phong 0.4 } }
sphere { <0, 0, 0>, 0.8
  pigment { granite color_map { [0 rgb 0.95] [0.4 rgb <0.5, 0.45, 0.4>] [1 rgb 0.05] } scale 1.5 }
  finish { phong 0.6 }
}
sphere { <1.6, 0, 0>, 0.8
  pigment { spotted color_map { [0.3 rgb <0.2, 0.5, 0.2>] [0.7 rgb <0.9, 0.8, 0.3>] }
            turbulence <0.5, 0.3, 0.1> octaves 3 omega 0.7 lambda 2.2 scale 0.4 noise_generator 1 }
}
box { <-2.3, -1, 1.6>, <-0.9, 1.5, 2.2>
  pigment { wrinkles color_map { [0 rgb <0.3, 0.1, 0.0>] [1 rgb <1.0, 0.8, 0.5>] } scale 0.5 }
}
box { <-0.7, -1, 1.6>, <0.7, 1.5, 2.2>
  pigment { onion color_map { [0 rgb <0.1, 0.4, 0.8>] [1 rgb 1] } scale 0.3 translate <0.2, 0.1, 0> }
}
box { <0.9, -1, 1.6>, <2.3, 1.5, 2.2>
  pigment { dents color_map { [0 rgb 1] [1 rgb <0.6, 0, 0.3>] } scale 0.3 noise_generator 3 }
  rotate y * 10
}
