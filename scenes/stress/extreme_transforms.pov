// STRESS: extreme transforms. A sphere scaled <1000, 0.001, 1> (a thin,
// wide ellipsoid, normals rescaled by 1e6 : 1e-3), a sheared box (matrix),
// and a cube through a near-singular matrix (two rows differ by 1e-6, a
// condition number ~1e6: a slab 1e-6 thick) scaled back up by 1e6 across
// the slab -- together a plain shear, but its inverse is the product of a
// ~1e6-conditioned inverse and a 1e-6 scale.
// EXPECT: no NaN; the flat ellipsoid is one clean horizontal band with
// smooth shading; shapes and shading the same as POV-Ray.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -8> look_at <0, 0, 0> angle 50 }
light_source { <3, 8, -6> color rgb 1 }
background { color rgb <0.1, 0.1, 0.2> }
sphere { 0, 1 scale <1000, 0.001, 1> translate <0, -1.2, 0> pigment { color rgb <1, 0.6, 0.2> } }
box { -0.7, 0.7 matrix <1, 0, 0,  0.9, 1, 0,  0, 0.5, 1,  -2, 0.6, 0> pigment { color rgb <0.3, 0.8, 0.4> } }
box { -0.7, 0.7 matrix <1, 0, 0,  1, 0.000001, 0,  0, 0, 1,  0, 0, 0> scale <1, 1e6, 1> translate <2, 0.6, 0> pigment { color rgb <0.3, 0.5, 1> } }
cylinder { -x, x, 0.4 matrix <1, 0, 0,  0, 1, 0,  3, 0, 1,  0, 1.5, 1> pigment { color rgb <0.9, 0.9, 0.3> } }
