// #default in the middle of a scene: each untextured object takes the default in effect where
// it is placed (POV-Ray's Post_Process), not the one at the end of the file; objects with a
// pigment, normal or finish of their own build on the default of their place.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2.2, -6.5> look_at <0, 0.6, 0> }
light_source { <3, 6, -4> rgb 1 }
#declare Plain = union { sphere { <0, 0, 0>, 0.35 } box { <-0.3, -0.6, -0.3>, <0.3, -0.3, 0.3> } }
sphere { <-2.2, 0.5, 0>, 0.6 pigment { rgb <1, 0.3, 0.2> } }
object { Plain translate <-2.2, 1.9, 0.5> }
#default { finish { ambient 0.35 diffuse 0.4 phong 1 } }
sphere { <-0.7, 0.5, 0>, 0.6 pigment { rgb <0.2, 1, 0.3> } }
#default { pigment { rgb <0.3, 0.4, 1> } normal { bumps 0.5 scale 0.15 } }
union { sphere { <0.8, 0.5, 0>, 0.6 } cylinder { <0.8, 1.1, 0>, <0.8, 1.6, 0>, 0.15 pigment { rgb 1 } } }
object { Plain translate <0.8, 2.2, 0.5> }
box { <-3, -0.5, 1>, <3, -0.1, 2> finish { ambient 0 } }
#default { texture { pigment { checker rgb 0.9 rgb 0.1 } finish { ambient 0.1 } } }
plane { y, -0.5 }
light_source { <2.2, 1.8, 0.4> rgb 0.3 looks_like { sphere { 0, 0.25 } } }
#default { finish { reflection 0.3 } }
sphere { <2.2, 0.5, 0>, 0.6 pigment { rgb <1, 0.9, 0.2> } }
