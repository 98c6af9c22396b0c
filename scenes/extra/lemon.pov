// lemon (POV-Ray 3.8's; no POV-Ray 3.7 renders it): closed, pointed with sturm, a sphere's
// (its inner radius raised, with POV-Ray's warning), cut by a box in a difference, the rest of a
// sphere in an intersection with an inverse lemon, a declared one placed tilted and scaled, and an
// open one seen into.
// lemon_as_csg.pov is the same picture built of POV-Ray 3.7 shapes (tests/test_lemon.py compares).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2.2, -7.5> look_at <0, 0.1, 0> angle 52 }
light_source { <4, 8, -6> rgb 1 }
light_source { <-6, 3, -3> rgb 0.35 shadowless }
background { rgb <0.25, 0.3, 0.4> }
plane { y, -1.3 pigment { checker rgb 0.35 rgb 0.75 } }

#declare Lemon_Skin = texture { pigment { rgb <1, 0.85, 0.15> } finish { phong 0.6 phong_size 40 } }

lemon { <0, 1, 0>, 0.3, <0, -1, 0>, 0.5, 1.4 texture { Lemon_Skin } translate <-2.7, 0, 0.4> }
lemon { <0.6, 1.1, 0>, 0, <-0.6, -1.1, 0>, 0, 1.6 sturm
        pigment { rgb <0.4, 0.85, 0.3> } finish { specular 0.4 roughness 0.03 } translate <-0.9, 0, -0.8> }
lemon { <0, 0.6, 0>, 0.5, <0, -0.6, 0>, 0.1, 0.2 pigment { rgb <0.9, 0.4, 0.2> } translate <0.7, -0.6, -1.6> }
difference {
  lemon { <0, 1.1, 0>, 0.35, <0, -1.1, 0>, 0.35, 1.6 }
  box { <-2, 0, -2>, <0, 2, 0> }
  texture { Lemon_Skin } rotate 20*y translate <0.9, 0, 0.9>
}
intersection {
  sphere { 0, 0.9 }
  lemon { <0, 1.2, 0>, 0.2, <0, -1.2, 0>, 0.2, 2 inverse }
  pigment { rgb <0.5, 0.6, 1> } finish { phong 0.3 } translate <2.8, -0.4, 0.2>
}
#declare Small = lemon { <0, 0, 0.5>, 0.15, <0, 0, -0.5>, 0.25, 0.8 }
object { Small pigment { rgb <1, 0.6, 0.8> } rotate <50, 30, 0> scale 1.3 translate <2.3, 1.3, 2.2> }
lemon { <0, 0.5, 0>, 0.45, <0, -0.5, 0>, 0.45, 0.9 open pigment { rgb <0.95, 0.95, 0.8> }
        rotate -55*x translate <-1.75, -0.75, -2.5> }
