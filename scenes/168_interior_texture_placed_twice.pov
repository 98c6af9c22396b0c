// interior_texture on a declared shape with a texture of its own, placed both subtracted and plain:
// each placement is a shape of its own, its inside chosen by its own (turned or not) normal.  The
// subtracted sphere's cut face shows its outside texture (POV-Ray turns an inverted shape's
// normal), the plain one clipped open shows its interior texture inside.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.6, 0> angle 55 }
light_source { <-4, 9, -5> color rgb 1 }
light_source { <5, 4, -6> color rgb 0.3 }
plane { y, 0 pigment { rgb 0.6 } }
#declare Ball = sphere { 0, 0.8
  texture { pigment { rgb <0.9, 0.2, 0.1> } finish { phong 0.3 } }
  interior_texture { pigment { checker rgb <0.2, 0.4, 0.9> rgb 1 scale 0.2 } }
}
difference {
  box { <-1, 0, -1>, <1, 1.2, 1> pigment { rgb <0.9, 0.9, 0.5> } }
  object { Ball translate <0.3, 1.1, -0.5> }
  translate <-1.6, 0, 0>
}
object { Ball clipped_by { plane { -z, 0.1 } } rotate 25*x translate <1.4, 0.9, 0> }
object { Ball inverse clipped_by { plane { -z, 0.2 } } translate <1.4, 0.9, -1.7> scale 0.5 }
