// A smooth height field sampled from a function (rolling hills), with a water level.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 0.9, -0.9> look_at <0.5, 0.1, 0.5> angle 55 }
light_source { <-2, 4, -3> color rgb 1 }
background { color rgb <0.55, 0.7, 0.9> }
height_field {
  function 96, 96 { 0.5 + 0.25 * sin(x * 9) * cos(y * 7) + 0.15 * sin((x + y) * 17) }
  smooth
  water_level 0.2
  pigment { color rgb <0.4, 0.7, 0.3> }
  finish { phong 0.3 }
  scale <1, 0.4, 1>
}
plane { y, 0.09 pigment { color rgb <0.15, 0.3, 0.7> } }
