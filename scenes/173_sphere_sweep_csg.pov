// sphere_sweep in CSG: a box with a linear sweep's groove cut out (difference), a b_spline sweep
// kept inside a sphere (intersection), a cubic sweep clipped by a plane, and a sweep subtracted
// from a sphere as a solid (its inside test), all with long segments (POV-Ray's inside test misses
// points inside both end spheres of a segment: none here).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.3, 0> angle 54 }
light_source { <-5, 9, -6> color rgb 1 }
light_source { <6, 4, -4> color rgb 0.35 }
plane { y, -1 pigment { checker color rgb 0.85 color rgb 0.55 } }

difference {
  box { <-1, -1, -1>, <1, 0.4, 1> }
  sphere_sweep { linear_spline 3, <-1.5, 0.4, -1.5>, 0.35, <0, 0.4, 0.2>, 0.5, <1.5, 0.4, -1.2>, 0.3 }
  pigment { color rgb <0.9, 0.75, 0.5> } finish { phong 0.5 }
  rotate <0, 20, 0> translate <-3, 0, 0.5>
}
intersection {
  sphere_sweep { b_spline 5, <-2, 0, 0>, 0.6, <-1, 1.5, 0>, 0.6, <0, -1, 0>, 0.7, <1, 1.5, 0>, 0.6,
    <2, 0, 0>, 0.6 }
  sphere { <0, 0.3, 0>, 0.9 }
  pigment { color rgb <0.4, 0.6, 0.9> } finish { specular 0.5 roughness 0.02 }
  translate <-0.3, -0.1, 0>
}
sphere_sweep { cubic_spline 5, <-1, -1, 0>, 0.2, <0, 0, 0>, 0.35, <0.8, 1, 0.3>, 0.4, <1.2, -0.5, 0>, 0.3,
  <2, -1, 0>, 0.2
  clipped_by { plane { <0.3, 1, -0.2>, 0.5 } }
  pigment { color rgb <0.5, 0.85, 0.4> } finish { phong 0.4 } translate <1.8, -0.4, 0.2> }
difference {
  sphere { 0, 0.8 }
  sphere_sweep { linear_spline 2, <-1.2, 0.2, -1.2>, 0.1, <1.2, 0.2, 1.2>, 0.45 }
  pigment { color rgb <0.8, 0.5, 0.9> } translate <0.8, -0.2, -2.4>
}
