// interior_texture: the inside of a surface, seen where the surface faces away from the ray (through
// the clear parts of an outer texture, into a cut-open shell), in shadows too; a union's
// interior_texture handed to members with textures of their own, and one with a normal pattern.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -7> look_at <0, 0.8, 0> angle 52 }
light_source { <-4, 9, -5> color rgb 1 }
light_source { <5, 4, -6> color rgb 0.3 }
plane { y, 0 pigment { checker rgb 0.85 rgb 0.55 } }

sphere { <-2.2, 1.1, 0>, 1.1
  texture { pigment { gradient y color_map { [0 rgb <0.9, 0.6, 0.2>] [0.5 rgb <0.9, 0.6, 0.2>] [0.5 rgbf 1] [1 rgbf 1] }
                      scale 0.4 } finish { phong 0.5 } }
  interior_texture { pigment { rgb <0.2, 0.4, 0.9> } normal { bumps 0.6 scale 0.1 } }
}

sphere { <0.4, 1.1, 0.3>, 1.1
  texture { pigment { rgb <0.8, 0.8, 0.85> } finish { specular 0.4 } }
  interior_texture { pigment { checker rgb <1, 0.3, 0.2> rgb <1, 0.9, 0.3> scale 0.25 } }
  clipped_by { plane { y, 1.4 } }
}

union {
  box { <-0.5, 0, -0.5>, <0.5, 1, 0.5> texture { pigment { rgb <0.3, 0.8, 0.4> } } }
  sphere { <0, 1.2, 0>, 0.45 }
  texture { pigment { rgb <0.9, 0.9, 0.3> } }
  interior_texture { pigment { rgb <0.7, 0.2, 0.7> } }
  clipped_by { box { <-0.6, -0.1, -0.1>, <0.6, 1.3, 0.6> } }
  rotate -25*y translate <2.6, 0, -0.6>
}
