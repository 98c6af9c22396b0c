// Fog on cut faces (POV-Ray 3.7): the camera stands in the tunnel a box cuts through a cutaway
// sphere (inside the sphere, inside the subtracted box: inside no object, so the fog reaches it),
// and sees the tunnel's cut faces, a clipped sphere's open inside cut by an intersection (right)
// and a box hollowed by a clipped sphere (left) through the fog, each face fogged over its whole
// distance from the camera.  (Compared: it matched before this session too; it pins the rule.)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.2, 0.5, -1> look_at <0, 0, 6> angle 70 }
light_source { <-6, 10, -8> color rgb 1 }
background { color rgb <0.3, 0.35, 0.45> }
fog { distance 5 color rgbf <0.8, 0.8, 0.85, 0.1> }
plane { y, -1.2 pigment { checker rgb 0.8 rgb 0.4 } }
difference {
  sphere { 0, 3 pigment { checker rgb <1, 0.8, 0.2>, rgb <0.2, 0.6, 0.2> scale 0.35 } }
  box { <-1, -1, -2>, <1, 1, 5> }
  cutaway_textures
}
sphere { <0, 0, 7>, 1 pigment { rgb <0.8, 0.3, 0.8> } }
intersection {
  sphere { <0, 0, 0>, 3 pigment { rgb <0.3, 0.6, 1> } clipped_by { plane { y, 0.8 } } }
  box { <-1, -1, -2>, <1, 2, 5> }
  translate <4, 0, 0>
}
difference {
  box { <-3, -1, -3>, <3, 3, 3> pigment { rgb <0.9, 0.5, 0.5> } }
  sphere { <0, 0.5, 0>, 2.5 clipped_by { plane { -z, 0.5 } } }
  translate <-4.5, 0, 4>
}
