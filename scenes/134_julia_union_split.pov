// A union the kernels flatten in part: a julia fractal and a sphere become rows of the flat table,
// the height field cut by a box (CSG that POV-Ray decides by point-inside tests) stays a numpy node.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.6, -3.4> look_at <0, 0.1, 0> angle 50 }
light_source { <-3, 5, -4> color rgb 1 }
light_source { <4, 3, -2> color rgb 0.3 }
background { color rgb <0.2, 0.25, 0.35> }
union {
  julia_fractal {
    <-0.083, 0.0, -0.83, -0.025>
    quaternion cube
    max_iteration 6
    precision 15
    pigment { color rgb <0.9, 0.6, 0.3> }
    finish { phong 0.5 }
    scale 0.7
    rotate y * 30
    translate <-0.5, 0.2, 0>
  }
  sphere { <0.9, 0.1, 0.3>, 0.4 pigment { color rgb <0.3, 0.5, 0.9> } }
  intersection {
    height_field {
      function 48, 48 { 0.5 + 0.3 * sin(x * 7) * cos(y * 5) }
      smooth
      translate <-0.5, 0, -0.5>
      scale <3, 0.5, 3>
    }
    box { <-1.2, -1, -1.2>, <1.2, 1, 1.2> }
    pigment { color rgb <0.4, 0.7, 0.3> }
    translate y * -0.9
  }
  translate x * 0.1
}
