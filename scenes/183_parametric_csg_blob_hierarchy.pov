// Parametric surfaces inside intersection, difference and clipped_by (traced by povc's numpy nodes,
// POV-Ray's inside tests: a parametric is never inside, inverted or not), and blobs with their
// component hierarchy on and off (POV-Ray's hierarchy only bounds the components: the same
// surface either way), compared with POV-Ray: nothing differs.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.3, 0> angle 48 }
light_source { <-5, 9, -7> color rgb 1 }
light_source { <5, 4, -5> color rgb 0.4 }
background { rgb <0.15, 0.2, 0.3> }
plane { y, -1.2 pigment { checker rgb 0.4 rgb 0.6 } }
#declare Torus = parametric {
  function { (1 + 0.35 * cos(v)) * cos(u) }
  function { 0.35 * sin(v) }
  function { (1 + 0.35 * cos(v)) * sin(u) }
  <0, 0>, <2 * pi, 2 * pi>
  contained_by { box { <-1.4, -0.4, -1.4>, <1.4, 0.4, 1.4> } }
  accuracy 0.001 max_gradient 2
}
intersection { object { Torus } box { <-2, -1, -2>, <2, 1, 0.3> } pigment { rgb <1, 0.8, 0.3> }
  rotate <-50, 0, 0> translate <-2.6, 0.5, 1> }
difference { box { <-1.2, -0.25, -1.2>, <1.2, 0.25, 1.2> } object { Torus } pigment { rgb <0.5, 0.8, 1> }
  scale 0.7 rotate <-30, 0, 0> translate <0, 0.3, 1.5> }
object { Torus clipped_by { plane { x, 0.4 } } pigment { rgb <0.6, 1, 0.5> } rotate <-60, 30, 0> translate <2.4, 0.4, 0.8> }
blob { threshold 0.6 sphere { <-0.5, 0, 0>, 1, 1 } sphere { <0.5, 0, 0>, 1, 1 } cylinder { <0, -0.6, 0>, <0, 0.7, 0>, 0.5, 1 }
  hierarchy off pigment { rgb <1, 0.6, 0.3> } translate <-1.2, 0, -2> }
blob { threshold 0.6 sphere { <-0.5, 0, 0>, 1, 1 } sphere { <0.5, 0, 0>, 1, -1 } cylinder { <0, -0.6, 0>, <0, 0.7, 0>, 0.5, 1 }
  hierarchy on pigment { rgb <0.7, 0.6, 1> } translate <1.4, 0, -2> }
