// A quadratic lathe whose profile's last segment, from <0, 2> to <0, 2.6>, overshoots the axis (its
// radius down to -0.2): the surface x(w)^2 turns about the axis is a spindle on top, which POV-Ray
// meets only where the ray crosses the segment's bounding ring, whose radii it squares (bcyl.cpp):
// inside out, the ring has only an inner wall of radius 0.2, so rays down through both its caps
// miss the spindle (seen from straight above, back, only its rim shows) and rays through its wall meet it (the
// lathe lying on its side, front, shows it whole).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 11, -0.6> look_at <0, 0, -0.3> angle 36 }
light_source { <-5, 10, -6> color rgb 1 }
light_source { <4, 6, -3> color rgb 0.35 }
background { rgb <0.15, 0.2, 0.3> }
plane { y, 0 pigment { checker rgb 0.45 rgb 0.6 } }
#declare L = lathe { quadratic_spline 7, <0, -0.2>, <0, 0>, <1, 0.2>, <1.2, 1>, <1.6, 1.6>, <0, 2>, <0, 2.6> }
object { L pigment { rgb <1, 0.8, 0.4> } translate <-1.1, 0, 0.5> }
object { L pigment { rgb <0.5, 0.8, 1> } scale 0.8 translate <1.1, 0, 0.5> }
object { L pigment { rgb <0.9, 0.55, 0.7> } scale 0.6 rotate <0, 0, 90> translate <0.5, 0.75, -2.2> }
