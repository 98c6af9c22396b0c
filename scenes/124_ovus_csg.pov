// An ovus in CSG: an egg with a box bitten out of it (difference), an egg cut by a sphere
// (intersection), a transparent merge of two eggs (no inner surfaces), an egg clipped by a
// plane and an egg bounded by a box.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.6, 0> angle 52 }
light_source { <-5, 9, -6> color rgb 1 }
light_source { <6, 4, -4> color rgb 0.35 }
plane { y, -1 pigment { checker color rgb 0.85 color rgb 0.55 } }

difference {
  ovus { 1, 0.6 }
  box { <0, 0, -2>, <2, 2, 0> }
  pigment { color rgb <0.9, 0.75, 0.5> } finish { phong 0.5 }
  rotate <0, -20, 0> translate <-3, 0, 0.5>
}
intersection {
  ovus { 0.7, 1.1 sturm }
  sphere { <0.4, 0.6, -0.3>, 1 }
  pigment { color rgb <0.4, 0.6, 0.9> } finish { specular 0.5 roughness 0.02 }
  translate <-0.8, -0.4, 0.2>
}
merge {
  ovus { 0.8, 0.5 }
  ovus { 0.6, 0.9 rotate <0, 0, -50> translate <0.5, 0.3, 0> }
  pigment { color rgb <0.9, 0.3, 0.3> transmit 0.6 }
  translate <1.3, -0.2, 0.2>
}
ovus { 0.9, 0.7 clipped_by { plane { <1, 0.3, -1>, 0.1 } }
  pigment { color rgb <0.5, 0.85, 0.4> } finish { phong 0.4 } translate <3.4, 0.0, 0.8> }
ovus { 0.5, 0.8 bounded_by { box { <-0.6, -0.6, -0.6>, <0.6, 1.4, 0.6> } }
  pigment { color rgb <0.8, 0.5, 0.9> } translate <0.5, -0.5, -2.3> }
