// STRESS: spheres that touch at one point, merged, seen through a
// transparent pigment (merge removes the inner surfaces, so only the outer
// skin shows). Three spheres in a row touch at x = -0.8 and x = 0.8; the
// camera's central row passes close to both contact points. With
// `#declare Reference = 1;` the outer spheres are moved 1e-6 apart, so
// nothing touches -- a difference far below a pixel.
// EXPECT: the same image as the Reference twin: no speckles or holes at the
// contact points (the little triangles of background between the outlines
// above and below them are real), the same every render, no NaN.
#version 3.7;
#ifndef (Reference) #declare Reference = 0; #end
#declare Gap = (Reference ? 1e-6 : 0);
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -6> look_at <0, 0, 0> angle 55 }
light_source { <3, 5, -6> color rgb 1 }
background { color rgb <0.1, 0.1, 0.2> }
plane { z, 2 pigment { color rgb <0.8, 0.8, 0.7> } }
merge {
  sphere { <-1.6 - Gap, 0, 0>, 0.8 }
  sphere { <0, 0, 0>, 0.8 }
  sphere { <1.6 + Gap, 0, 0>, 0.8 }
  pigment { color rgbt <1, 0.5, 0.3, 0.6> }
}
