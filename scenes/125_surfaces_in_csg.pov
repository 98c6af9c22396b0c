// Surfaces without volume in CSG, as POV-Ray's inside tests decide: a disc's inside is the
// half-space behind it, so intersected with a box it keeps the box's lower half and the part of
// the disc inside the box (the box's inside shows where the disc's rim leaves its corners open);
// a triangle, a polygon, a mesh without inside_vector and a bicubic_patch are never inside
// (inverse or not): intersected with a solid they keep their part inside it, and subtracted
// from one they keep the same part and take the solid's surface away.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4.5, -7> look_at <0, 0.1, 0> angle 55 }
light_source { <-5, 9, -6> color rgb 1 }
light_source { <6, 4, -4> color rgb 0.35 }
plane { y, -1 pigment { checker color rgb 0.85 color rgb 0.55 } }

intersection {                  // the box's lower half, capped by the disc (open at the corners)
  disc { <0, 0.2, 0>, <0, 1, 0>, 1.0 }
  box { <-0.8, -0.6, -0.8>, <0.8, 0.6, 0.8> }
  pigment { color rgb <0.9, 0.75, 0.5> } finish { phong 0.4 }
  rotate <0, 25, 0> translate <-2.8, -0.3, 0.6>
}
difference {                    // the box's upper half: the disc's inverse inside is above it
  box { <-0.7, -0.6, -0.7>, <0.7, 0.6, 0.7> }
  disc { <0, -0.1, 0>, <0.3, 1, 0>, 2 }
  pigment { color rgb <0.5, 0.85, 0.4> } finish { phong 0.4 }
  rotate <0, -20, 0> translate <-0.7, -0.3, 1.8>
}
intersection {                  // the part of a triangle inside a sphere
  triangle { <-1.5, -0.8, 0>, <1.5, -0.8, 0.3>, <0, 1.6, -0.2> }
  sphere { <0, 0, 0>, 0.9 }
  pigment { color rgb <0.4, 0.6, 0.9> } finish { specular 0.5 roughness 0.02 }
  rotate <-30, 20, 0> translate <0.9, 0.1, -0.6>
}
difference {                    // the part of a polygon inside a box (the box itself goes)
  box { <-0.6, -0.6, -0.6>, <0.6, 0.6, 0.6> }
  polygon { 5, <-1, -1>, <1, -1>, <1.2, 0.8>, <-0.9, 1>, <-1, -1> }
  pigment { color rgb <0.9, 0.3, 0.3> }
  rotate <-50, 30, 0> translate <2.6, 0.0, 0.8>
}
intersection {                  // a mesh without inside_vector, cut by a sphere
  mesh {
    triangle { <-1, 0, -1>, <1, 0, -1>, <0, 0.8, 0> }
    triangle { <1, 0, -1>, <1, 0, 1>, <0, 0.8, 0> }
    triangle { <1, 0, 1>, <-1, 0, 1>, <0, 0.8, 0> }
    triangle { <-1, 0, 1>, <-1, 0, -1>, <0, 0.8, 0> }
  }
  sphere { <0, 0.3, 0>, 0.8 }
  pigment { color rgb <0.8, 0.5, 0.9> } finish { phong 0.5 }
  translate <1.4, -0.8, -2.2>
}
intersection {                  // a bicubic_patch inside a box
  bicubic_patch { type 1 flatness 0.01 u_steps 3 v_steps 3
    <-1, 0, -1>, <-0.3, 0.6, -1>, <0.3, -0.6, -1>, <1, 0, -1>,
    <-1, 0.5, -0.3>, <-0.3, 1.2, -0.3>, <0.3, 0.2, -0.3>, <1, 0.4, -0.3>,
    <-1, 0.2, 0.3>, <-0.3, 0.4, 0.3>, <0.3, 1.0, 0.3>, <1, 0.5, 0.3>,
    <-1, 0, 1>, <-0.3, -0.2, 1>, <0.3, 0.4, 1>, <1, 0, 1> }
  box { <-0.7, -0.5, -0.7>, <0.7, 1, 0.7> }
  pigment { color rgb <1, 0.85, 0.3> } finish { phong 0.3 }
  rotate <-20, 0, 0> translate <-1.5, -0.6, -2.3>
}
