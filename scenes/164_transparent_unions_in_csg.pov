// A plain union inside CSG keeps its members' surfaces inside one another, as POV-Ray's union lists
// every member's crossing: seen through a filtering surface they show (left: two spheres united and
// cut by a box; right: a union of a box and a cylinder less a sphere).  A merge in the same place has
// none (middle).  The compiled kernels' union drops them, so these CSG are traced by numpy's nodes.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0, 0> angle 50 }
light_source { <-5, 9, -6> color rgb 1 }
light_source { <6, 4, -4> color rgb 0.35 }
plane { y, -1 pigment { checker color rgb 0.85 color rgb 0.55 } }

intersection {
  union { sphere { <-0.4, 0, 0>, 0.8 } sphere { <0.4, 0, 0>, 0.8 } }
  box { <-1.5, -0.5, -1.5>, <1.5, 0.5, 1.5> }
  pigment { rgbf <0.9, 0.6, 0.5, 0.7> } finish { phong 0.6 }
  translate <-2.4, 0, 0.3>
}
intersection {
  merge { sphere { <-0.4, 0, 0>, 0.8 } sphere { <0.4, 0, 0>, 0.8 } }
  box { <-1.5, -0.5, -1.5>, <1.5, 0.5, 1.5> }
  pigment { rgbf <0.5, 0.9, 0.6, 0.7> } finish { phong 0.6 }
  translate <0, 0, 1.2>
}
difference {
  union {
    box { <-0.7, -0.7, -0.7>, <0.7, 0.7, 0.7> }
    cylinder { <0, -1, 0>, <0, 1, 0>, 0.35 pigment { rgbf <0.3, 0.5, 1, 0.5> } }
  }
  sphere { <0.6, 0.6, -0.6>, 0.6 }
  pigment { rgbf <1, 0.9, 0.6, 0.6> } finish { phong 0.4 }
  rotate <0, 25, 0> translate <2.2, 0, 0>
}
