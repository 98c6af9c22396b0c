// STRESS: grazing rays at sphere silhouettes, and grazing light. A large
// sphere fills most of the view so that many pixel rays pass within a
// fraction of a pixel of its outline (b^2 - ac ~ 0); the light sits almost
// in the plane of the outline (behind and to the side), so the lit part is
// a thin crescent at grazing light.
// EXPECT: a clean outline (no stray pixels outside, no holes inside), a
// smooth crescent without acne, no NaN; the same image as POV-Ray.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -5> look_at <0, 0, 0> angle 45 }
light_source { <30, 4, 6> color rgb 1 }
background { color rgb <0.1, 0.1, 0.2> }
sphere { 0, 1.9 pigment { color rgb <0.9, 0.8, 0.7> } finish { ambient 0.05 phong 0.6 } }
