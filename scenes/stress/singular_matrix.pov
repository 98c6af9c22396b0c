// STRESS: a singular matrix. The second column of the matrix equals the
// first, so the transform squashes space onto a plane and has no inverse;
// rays cannot be carried into the object's space.
// EXPECT: the scene is refused with a clear FILE:LINE:COL error at the
// matrix (povc); POV-Ray refuses it too (its message names a singular
// matrix). No image.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0, 0> }
light_source { <3, 6, -4> color rgb 1 }
box { -1, 1
      matrix <1, 1, 0,  0, 0, 0,  0, 0, 1,  0, 0, 0>
      pigment { color rgb 1 } }
