// interior_texture in CSG, as POV-Ray chooses it: a subtracted (inverted) shape's normal is turned
// over, so a bowl's inner wall and its cut face show the outside texture, a subtracted quadric's
// (whose inversion turns its normal twice) the inside; the bodies texture { } takes (checker, tiles,
// material_map, object, with uv_mapping) taken by interior_texture { } and material { } too.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.6, 0> angle 55 }
light_source { <-4, 9, -5> color rgb 1 }
light_source { <5, 4, -6> color rgb 0.3 }
plane { y, 0 pigment { rgb 0.6 } }
#declare Out = texture { pigment { rgb <0.9, 0.2, 0.1> } finish { phong 0.3 } }
#declare In = texture { pigment { checker rgb <0.2, 0.4, 0.9> rgb 1 scale 0.2 } }
// a bowl: the inner sphere subtracted, the top cut by a box
difference {
  sphere { 0, 1 } sphere { 0, 0.8 } box { <-2, 0.3, -2>, <2, 2, 2> }
  texture { Out } interior_texture { In } translate <-2.3, 1, 0>
}
// a box less a quadric ellipsoid and a plane's half-space: the cavity shows the inside
difference {
  box { -0.9, 0.9 }
  quadric { <1, 1, 1>, <0, 0, 0>, <0, 0, 0>, -0.75 }
  plane { -y, -0.4 }
  texture { Out }
  interior_texture { checker texture { pigment { rgb <0.2, 0.8, 0.3> } } texture { pigment { rgb 1 } } scale 0.25 }
  translate <0, 0.9, 0.3>
}
// an intersection with an inverse sphere: its dent shows the outside
intersection {
  cylinder { <0, -0.8, 0>, <0, 0.8, 0>, 0.9 }
  sphere { <0, 0.8, 0>, 0.7 inverse }
  texture { Out } interior_texture { In }
  translate <2.3, 0.8, 0>
}
// open spheres cut by clipped_by, seen inside: tiles, an object pattern, a uv-mapped checker and a
// material's interior_texture
#declare Cut = plane { -z, -0.15 }
sphere { 0, 0.55
  texture { Out }
  interior_texture { tiles { texture { pigment { rgb <0.3, 0.3, 1> } } tile2 texture { pigment { rgb 1 } } } scale 0.15 }
  clipped_by { object { Cut } } rotate 30*x translate <-2.1, 0.6, -2>
}
sphere { 0, 0.55
  texture { Out }
  interior_texture { object { sphere { <0, 0.3, 0>, 0.35 } texture { pigment { rgb <0.2, 0.7, 0.7> } }
                              texture { pigment { rgb <1, 1, 0.4> } } } }
  clipped_by { object { Cut } } rotate 30*x translate <-0.7, 0.6, -2>
}
sphere { 0, 0.55
  texture { Out }
  interior_texture { uv_mapping checker texture { pigment { rgb <1, 0.8, 0.2> } } texture { pigment { rgb 0.2 } }
                     scale 0.1 }
  clipped_by { object { Cut } } rotate 30*x translate <0.7, 0.6, -2>
}
#declare Painted = material {
  texture { Out }
  interior_texture { pigment { rgb <0.6, 0.2, 0.8> } }
}
sphere { 0, 0.55 material { Painted } clipped_by { object { Cut } } rotate 30*x translate <2.1, 0.6, -2> }
