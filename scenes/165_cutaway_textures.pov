// cutaway_textures (POV-Ray 3.7): the faces untextured members cut show the textures of the
// members around them.  Left: a difference of a textured union (two halves of different colours)
// minus an untextured box: the cut faces show the half they lie in.  Middle: an intersection of a
// checkered sphere and an untextured box, cutaway (the box's faces show the checker) beside the
// same intersection without the flag (the box's faces show the default texture).  Right: an
// intersection of two textured spheres and an untextured cylinder: where both spheres hold the cut
// face it shows their average.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4.5, -9> look_at <0, 0, 0> angle 50 }
light_source { <-6, 10, -8> color rgb 1 }
light_source { <8, 6, -4> color rgb 0.4 }
background { color rgb <0.3, 0.35, 0.45> }
plane { y, -1.2 pigment { rgb 0.55 } }

#declare Halves = union {
  sphere { 0, 1 pigment { rgb <0.9, 0.2, 0.1> } clipped_by { plane { x, 0 } } }
  sphere { 0, 1 pigment { rgb <0.1, 0.3, 0.9> } clipped_by { plane { -x, 0 } } }
}
difference {
  object { Halves }
  box { <-0.5, 0, -1.5>, <1.5, 1.5, 0.3> }
  cutaway_textures interior { ior 1.3 }     // (an interior gives the object no texture)
  rotate y * 25
  translate <-3.3, 0, 0>
}
#declare Cut = intersection {
  sphere { 0, 1 pigment { checker rgb <1, 0.8, 0.2>, rgb <0.2, 0.6, 0.2> scale 0.35 } finish { phong 0.4 } }
  box { <-1, -1, -1>, <1, 0.4, 0.5> }
}
object { Cut cutaway_textures rotate y * -30 translate <-1.1, 0, 0> }
object { Cut rotate y * -30 translate <1.1, 0, 0> }
intersection {
  sphere { <-0.35, 0, 0>, 1 pigment { rgb <1, 1, 0.2> } }
  sphere { <0.35, 0, 0>, 1 pigment { rgb <0.2, 1, 1> } }
  cylinder { <0, 0, -2>, <0, 0, 2>, 0.8 }
  cutaway_textures
  rotate x * -35
  translate <3.3, 0, 0>
}
