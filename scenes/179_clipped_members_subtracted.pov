// Clipped objects in CSG as POV-Ray 3.7 tests them: a member's Inside_Object asks its clips as they
// are and the object turned over where the CSG turns it (inverting never touches clips), and a CSG
// member turned over is turned member by member (an intersection or difference becomes the merge of
// its members turned over, a union their intersection).  Left: a subtracted clipped sphere takes
// the whole box beyond its clipping plane away (only x < 0.3 is left, the sphere's dent in it).
// Right: an inverse clipped sphere intersected keeps the box outside the sphere, below the clip.
// Front, left: a subtracted union of a clipped sphere and a post.  Front, right: a subtracted
// difference (a sphere minus a clipped sphere): the box keeps the clipped sphere's part.
// 95.3% of pixels before at 160x120 (100% now).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1, 5, -9> look_at <0, -0.3, 0> angle 60 }
light_source { <-4, 9, -5> color rgb 1 }
background { rgb <0.3, 0.4, 0.5> }
plane { y, -1.5 pigment { checker rgb 0.8 rgb 0.4 } }
difference {
  box { -1, 1 pigment { rgb <1, 0.6, 0.2> } }
  sphere { <0, 0.5, -0.5>, 0.8 clipped_by { plane { x, 0.3 } } }
  translate <-3.3, 0, 1.4>
}
intersection {
  box { -1, 1 pigment { rgb <0.3, 0.6, 1> } }
  sphere { 0, 1.3 clipped_by { plane { y, 0.5 } } inverse }
  translate <3.3, 0, 1.4>
}
difference {
  box { -1, 1 pigment { rgb <1, 0.85, 0.3> } }
  union { sphere { <0, 0.5, -0.5>, 0.8 clipped_by { plane { x, 0.3 } } } box { <-0.2, -2, -0.2>, <0.2, 2, 0.2> } }
  translate <-1.1, 0, -1.4>
}
difference {
  box { -1, 1 pigment { rgb <0.5, 0.9, 0.5> } }
  difference { sphere { 0, 1.3 } sphere { <0, 0, -1>, 0.5 clipped_by { plane { y, 0.2 } } } }
  translate <1.1, 0, -1.4>
}
