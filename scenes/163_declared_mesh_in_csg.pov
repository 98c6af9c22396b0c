// A declared mesh without inside_vector placed by object { } in CSG, as the mesh itself: POV-Ray's
// inside test of it is false, inverse or not.  Subtracted from a box it takes the box away and
// keeps its own part inside the box; intersected with a sphere it keeps its part in the sphere; in a
// merge with a sphere its part outside the sphere; a sphere less a union of it and a cube keeps its
// part inside the sphere and outside the cube (the union inverted is the intersection of its
// members inverted, and the sphere's surface goes).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4.5, -7> look_at <0, 0.1, 0> angle 55 }
light_source { <-5, 9, -6> color rgb 1 }
light_source { <6, 4, -4> color rgb 0.35 }
plane { y, -1 pigment { checker color rgb 0.85 color rgb 0.55 } }

#declare Tent = mesh {
  triangle { <-1, 0, -1>, <1, 0, -1>, <0, 0.8, 0> }
  triangle { <1, 0, -1>, <1, 0, 1>, <0, 0.8, 0> }
  triangle { <1, 0, 1>, <-1, 0, 1>, <0, 0.8, 0> }
  triangle { <-1, 0, 1>, <-1, 0, -1>, <0, 0.8, 0> }
  pigment { color rgb <0.8, 0.5, 0.9> }
}

difference {
  box { <-0.6, -0.2, -0.6>, <0.6, 0.5, 0.6> }
  object { Tent }
  pigment { color rgb <0.9, 0.75, 0.5> }
  rotate <0, 25, 0> translate <-2.6, -0.6, 0.8>
}
intersection {
  sphere { <0, 0.3, 0>, 0.75 }
  object { Tent scale 1.2 }
  pigment { color rgb <0.5, 0.85, 0.4> }
  translate <-0.2, -0.8, 1.6>
}
merge {
  sphere { <0, 0.2, 0>, 0.5 pigment { color rgb <0.4, 0.6, 0.9> } }
  object { Tent }
  translate <2.3, -0.8, 0.8>
}
difference {
  sphere { <0, 0.3, 0>, 0.8 }
  union {
    object { Tent }
    box { <-0.3, -0.3, -0.3>, <0.3, 0.3, 0.3> translate <0.6, 0.6, -0.6> }
  }
  pigment { color rgb <0.95, 0.6, 0.4> } finish { phong 0.4 }
  rotate <0, -30, 0> translate <0.9, -0.8, -1.6>
}
