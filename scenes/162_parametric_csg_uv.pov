// uv_mapping on CSG holding a parametric surface: a torus by parametric functions cut by a box,
// and a box cut by a union of a parametric saddle and a sphere (the saddle is never inside: the
// box's faces stay inside the sphere, the saddle inside the box), each uv-mapped as a whole; the
// parametric's uv is the (u, v) its search ended on, the box's and the sphere's their own.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.6, -5> look_at <0, 0, 0> angle 48 }
light_source { <-5, 8, -6> rgb 1 }
light_source { <6, 4, -3> rgb 0.35 shadowless }
background { rgb <0.2, 0.25, 0.35> }

intersection {
  parametric {
    function { (0.7 + 0.3*cos(v))*cos(u) }
    function { 0.3*sin(v) }
    function { (0.7 + 0.3*cos(v))*sin(u) }
    <0, 0>, <2*pi, 2*pi>
    contained_by { sphere { 0, 1.05 } }
    max_gradient 1.5
    accuracy 0.004
    precompute 16 x, y, z
  }
  box { <-1.2, -0.5, -1.2>, <0.4, 0.5, 1.2> }
  texture { uv_mapping pigment { checker rgb <1, 0.55, 0.15> rgb <0.2, 0.3, 0.8> scale <pi/4, pi/2, 1> }
            finish { phong 0.5 } }
  rotate <-40, 0, 10>
  translate <-1.2, 0, 0>
}
intersection {
  box { <-0.7, -0.5, -0.7>, <0.7, 0.5, 0.7> }
  union {
    parametric {
      function { u }
      function { 0.4*(u*u - v*v) }
      function { v }
      <-1, -1>, <1, 1>
      contained_by { box { <-1, -0.5, -1>, <1, 0.5, 1> } }
      accuracy 0.003
    }
    sphere { <0.5, 0.5, -0.5>, 0.45 }
  }
  texture { uv_mapping pigment { gradient x color_map { [0 rgb <0.9, 0.2, 0.2>] [1 rgb <1, 0.9, 0.3>] } scale 0.5 } }
  rotate <-25, 20, 0>
  translate <1.2, 0, 0.3>
}
