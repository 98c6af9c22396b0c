// STRESS: grazing rays on a plane towards the horizon. The camera is one
// unit above a checkered plane and looks level at the horizon: the rows just
// below the horizon meet the plane at t from 1e3 to beyond 1e7 (POV-Ray's
// far limit), at angles down to ~1e-7 radians; the centre row is exactly
// parallel to the plane (d.y == 0 at odd heights).
// EXPECT: no NaN or infinite pixel; plane below the horizon up to the far
// limit, background above and beyond; the same image as POV-Ray (the
// checker aliases near the horizon -- no antialiasing -- but it aliases the
// same way in both renderers when the hit points agree).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, 0> look_at <0, 1, 1> angle 60 }
light_source { <100, 1000, -500> color rgb 1 }
background { color rgb <0.3, 0.5, 0.9> }
plane { y, 0 pigment { checker color rgb 1 color rgb <0.2, 0.3, 0.4> } }
