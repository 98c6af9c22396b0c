// A clipped object in a difference or intersection, as POV-Ray 3.7 tests it: its Inside_Object asks
// the clips as they are and the object inverted where the difference subtracts it (the clips are
// never inverted), so a subtracted clipped sphere takes away the whole box beyond its clipping plane
// (left: only x < 0.3 is left, the sphere's dent in it), and an inverse clipped sphere intersected
// keeps the box outside the sphere and below the clip (right).  85.4% before at 160x120.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <2, 3, -5> look_at 0 angle 50 }
light_source { <-4, 9, -5> color rgb 1 }
background { rgb <0.3, 0.4, 0.5> }
plane { y, -1.5 pigment { checker rgb 0.8 rgb 0.4 } }
difference {
  box { -1, 1 pigment { rgb <1, 0.6, 0.2> } }
  sphere { <0, 0.5, -0.5>, 0.8 clipped_by { plane { x, 0.3 } } }
  translate -1.2*x
}
intersection {
  box { -1, 1 pigment { rgb <0.3, 0.6, 1> } }
  sphere { 0, 1.3 clipped_by { plane { y, 0.5 } } inverse }
  translate 1.4*x
}
