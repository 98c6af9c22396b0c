// Parametric surfaces, searched as POV-Ray's fpmetric.cpp does: the Moebius strip of the
// distribution's portfolio/allobjects.pov (precompute 14), a torus in a sphere container,
// and the screw of the templates (Parametric_Surfaces/50_parametric_screw) in a union,
// each moved by transforms; they cast shadows on each other and on the floor.  (Containers
// fitted closely and coarse accuracies: every ray through a container runs the search.)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -7> look_at <0, 0.2, 0> angle 48 }
light_source { <-5, 8, -6> rgb 1 }
light_source { <6, 4, -3> rgb 0.35 shadowless }
background { rgb <0.2, 0.25, 0.35> }
plane { y, -1.3 pigment { checker rgb 0.8 rgb 0.45 scale 0.6 } }

parametric {                    // the Moebius strip
  function { cos(u) + v*cos(u/2)*cos(u) }
  function { sin(u) + v*cos(u/2)*sin(u) }
  function { v*sin(u/2) }
  <0, -0.3>, <2*pi, 0.3>
  contained_by { box { <-1.35, -1.35, -0.35>, <1.35, 1.35, 0.35> } }
  accuracy 0.003
  precompute 14, x, y, z
  rotate <-70, 20, 0>
  translate <-1.9, 0.1, 0.3>
  pigment { rgb <1, 0.55, 0.15> }
  finish { specular 0.4 }
}

parametric {                    // a torus, in a sphere
  function { (0.7 + 0.3*cos(v))*cos(u) }
  function { 0.3*sin(v) }
  function { (0.7 + 0.3*cos(v))*sin(u) }
  <0, 0>, <2*pi, 2*pi>
  contained_by { sphere { 0, 1.05 } }
  max_gradient 1.5
  accuracy 0.004
  precompute 16 x, y, z
  scale <1, 1.4, 1>
  rotate <-35, 0, 15>
  translate <0.2, -0.2, -0.6>
  pigment { rgb <0.3, 0.7, 1> }
  finish { phong 0.6 }
}

union {                         // the screw, on a ball
  parametric {
    function { u*v*sin(15*v) }
    function { v }
    function { u*v*cos(15*v) }
    <0, -1>, <1, 1>
    contained_by { box { <-1, -1, -1>, <1, 1, 1> } }
    max_gradient 5
    accuracy 0.0035
    precompute 12 x, y, z
  }
  sphere { <0, -1.1, 0>, 0.25 }
  scale 0.9
  rotate 20*y
  translate <2, 0.1, 0.8>
  pigment { rgb <0.9, 0.9, 0.85> }
  finish { phong 0.5 }
}
