// inverse with clipped_by, and the objects a camera ray starts in, as POV-Ray 3.7 has them: inverse
// turns the object over, never its clipped_by (a clipped inverse union is the space outside both
// boxes inside the sphere, without inner surfaces), and the camera is inside an object only where
// it is inside the object's bounding box too (an inverse shape's box is its shape's), its own clips
// left out: the fog reaches the camera although it stands outside every box and inside the inverse
// sphere's clipping half-space; the hollow shells seen from inside shadow one another as one solid.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.5, 0> angle 55 }
light_source { <-4, 9, -5> color rgb 1 }
background { rgb <0.3, 0.4, 0.5> }
fog { distance 9 color rgbf <0.7, 0.7, 0.8, 0.2> }
plane { y, -1 pigment { checker rgb 0.8 rgb 0.4 } }
union {
  box { <-1.5, -0.5, -0.5>, <0, 1, 0.5> } box { <-0.3, -0.8, -0.8>, <1.2, 0.6, 0.3> }
  pigment { rgb <1, 0.5, 0.2> } clipped_by { sphere { 0, 1.3 } } inverse
  translate <-1.6, 0, 0>
}
union {
  sphere { <0.6, 0.6, -0.6>, 0.7 } sphere { <-0.6, 0.6, -0.6>, 0.6 } inverse
  pigment { rgb <0.5, 0.8, 0.3> } clipped_by { box { -1, 1 } }
  translate <1.6, 0, 0.5>
}
sphere { <0, 1.8, 0.5>, 0.5 pigment { rgb <0.2, 0.6, 1> } clipped_by { plane { z, 0.6 } } inverse }
