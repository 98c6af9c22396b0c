// A height field made from a pigment function: POV-Ray samples the pigment into a 16-bit colour
// image and reads its heights as from any 16-bit colour image (grey 0.297 r + 0.589 g + 0.114 b).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 1.6, -1.2> look_at <0.5, 0.1, 0.5> angle 50 }
light_source { <-2, 5, -3> color rgb 1 }
light_source { <3, 2, -2> color rgb 0.3 }
plane { y, 0 pigment { rgb <0.3, 0.35, 0.4> } }

#declare Hills = pigment {
  bozo scale 0.25
  color_map { [0 rgb <0, 0.2, 0>] [0.6 rgb <0.9, 0.5, 0.1>] [1 rgb <0.2, 0.3, 1>] }
}
height_field {
  function 96, 96 { pigment { Hills } }
  smooth
  scale <1, 0.35, 1>
  pigment { gradient y color_map { [0 rgb <0.2, 0.5, 0.2>] [1 rgb <0.95, 0.95, 0.9>] } scale 0.35 }
  finish { phong 0.3 }
}
