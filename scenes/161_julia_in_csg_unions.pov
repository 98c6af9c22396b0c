// povc: warn-pct=99.5 reason="the julia fractal's crevices, where the march meets the surface within its precision (as in scene 103): 99.896% at 80x60, 99.885% at 160x120"
// A julia fractal in a union inside CSG: POV-Ray's union lists every member's crossing, the
// fractal's every one too (it marches on in CSG), and the intersection keeps those inside the box;
// so the fractal's far side shows through the gaps the box leaves (left).  Right: a box taken from
// a union of a julia fractal and a sphere (difference), which keeps the crossings outside the box.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.2, -7> look_at <0, 0.6, 0> angle 50 }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <3, 2, 8> color rgb <0.7, 0.7, 0.6> }
background { rgb <0.15, 0.2, 0.3> }
plane { y, -0.6 pigment { checker rgb 0.4 rgb 0.6 } }

intersection {
  union {
    julia_fractal { <-0.083, 0.0, -0.83, -0.025> quaternion sqr max_iteration 6 precision 15 }
    sphere { <0, -1.2, 0>, 0.5 pigment { rgb <0.3, 0.8, 0.5> } }
  }
  box { <-2, -2, -2>, <2, 2, 0.1> pigment { rgb <1, 0.9, 0.3> } }
  pigment { rgb <0.7, 0.4, 0.9> }
  scale 0.9 rotate <0, 150, 0> translate <-1.3, 0.9, 0.6>
}
difference {
  union {
    julia_fractal { <-0.083, 0.0, -0.83, -0.025> quaternion sqr max_iteration 6 precision 15 }
    sphere { <0.9, -0.6, 0>, 0.5 pigment { rgb <0.3, 0.5, 0.9> } }
  }
  box { <-2, -2, -2>, <2, 0.1, -0.2> }
  pigment { rgb <0.9, 0.6, 0.4> } finish { phong 0.4 }
  scale 0.9 rotate <0, -30, 0> translate <1.5, 0.9, 0.4>
}
