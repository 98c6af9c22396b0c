// clipped_by: surfaces cut open by other solids (no new surfaces, unlike intersection).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <2, 3, -5> look_at <0, 0, 0> }
light_source { <4, 6, -5> color rgb 1 }
plane { y, -1.2 pigment { checker color rgb 0.9 color rgb 0.4 } }
sphere { 0, 1 pigment { color rgb <1, 0.4, 0.2> } clipped_by { box { -1, <1, 0.3, 1> } } translate x * -1.2 }
#declare Cut = plane { z, 0 }
sphere { 0, 1 clipped_by { object { Cut } sphere { <0, 1, 0>, 1.3 } } pigment { color rgb <0.3, 0.6, 1> } rotate y * 40 translate x * 1.2 }
