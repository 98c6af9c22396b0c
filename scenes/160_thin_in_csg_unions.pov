// Surfaces without volume in unions inside CSG, as POV-Ray's CSG decides (csg.cpp): a union keeps
// every member's crossing (its inner ones too), and inverted it is the intersection of its members
// inverted.  Left: a box cut by a union of a disc and a triangle below it; beyond the disc's rim the
// ray passes the disc's plane into the solid and meets the triangle, which the union keeps.  Middle:
// the same with a sphere under the disc.  Right: a box minus a union of two triangles (POV-Ray:
// nothing, a triangle is never inside, inverse or not), a box minus a union of a sphere and a
// triangle (the triangle's part outside the sphere, inside the box), a box minus an intersection of
// a sphere and a triangle (the box carved by the sphere, and the triangle's part in the hole).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -7> look_at <0, 0.1, 0> angle 58 }
light_source { <-5, 9, -6> color rgb 1 }
light_source { <6, 4, -4> color rgb 0.35 }
plane { y, -1 pigment { checker color rgb 0.85 color rgb 0.55 } }

intersection {
  box { <-0.8, -0.6, -0.8>, <0.8, 0.6, 0.8> }
  union {
    disc { <0, 0.3, 0>, <0, 1, 0>, 0.7 }
    triangle { <-0.9, -0.1, -0.9>, <0.9, -0.2, -0.9>, <0, 0.0, 0.9> pigment { color rgb <0.3, 0.5, 0.9> } }
  }
  pigment { color rgb <0.9, 0.75, 0.5> } finish { phong 0.4 }
  rotate <0, 25, 0> translate <-3.0, -0.3, 0.8>
}
intersection {
  box { <-0.7, -0.6, -0.7>, <0.7, 0.6, 0.7> }
  union {
    disc { <0, 0.3, 0>, <0, 1, 0>, 0.6 }
    sphere { <0, -0.2, 0>, 0.45 pigment { color rgb <0.9, 0.3, 0.3> } }
  }
  pigment { color rgb <0.5, 0.85, 0.4> } finish { phong 0.4 }
  rotate <0, -20, 0> translate <-0.9, -0.3, 1.6>
}
difference {
  box { <-0.6, -0.6, -0.6>, <0.6, 0.6, 0.6> }
  union {
    triangle { <-1, -1, 0>, <1, -1, 0.2>, <0, 1, 0> }
    triangle { <-1, 0, -1>, <1, 0.1, -1>, <0, 0, 1> }
  }
  pigment { color rgb <0.9, 0.3, 0.9> }
  rotate <0, 30, 0> translate <1.0, -0.4, 1.6>
}
difference {
  box { <-0.6, -0.6, -0.6>, <0.6, 0.6, 0.6> }
  union {
    sphere { <0.3, 0.3, -0.3>, 0.5 }
    triangle { <-1, -0.9, 0>, <1, -0.9, 0.2>, <0, 1.2, -0.3> pigment { color rgb <1, 0.85, 0.3> } }
  }
  pigment { color rgb <0.4, 0.6, 0.9> } finish { specular 0.5 roughness 0.02 }
  rotate <-30, 20, 0> translate <2.9, 0.0, 0.6>
}
difference {
  box { <-0.6, -0.6, -0.6>, <0.6, 0.6, 0.6> }
  intersection {
    sphere { <0, 0.6, -0.1>, 0.55 }
    triangle { <-1, 0.5, -1>, <1, 0.5, -1>, <0, 0.7, 1> pigment { color rgb <0.2, 0.8, 0.8> } }
  }
  pigment { color rgb <0.95, 0.6, 0.4> } finish { phong 0.5 }
  rotate <0, -35, 0> translate <0.9, -0.3, -1.4>
}
