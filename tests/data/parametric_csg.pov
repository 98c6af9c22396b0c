// A parametric surface in CSG, as POV-Ray keeps it: it is never inside (inverted or not), so an
// intersection or difference keeps only its crossing inside (outside) the other members and drops
// theirs, a merge keeps everything that is not inside another member, clipped_by keeps what lies
// in the clipping solid.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -9> look_at 0 angle 50 }
light_source { <-4, 6, -8> rgb 1 }
#declare Wave = parametric {
  function { u } function { v } function { 0.3*sin(3*u)*cos(2*v) }
  <-1, -1>, <1, 1>
  max_gradient 2
  accuracy 0.005
}
intersection { object { Wave } sphere { 0, 0.9 } translate <-2.4, 1.2, 0> pigment { rgb <1, 0.4, 0.2> } }
difference { sphere { 0, 0.9 } object { Wave } translate <0, 1.2, 0> pigment { rgb <0.3, 1, 0.3> } }
difference { object { Wave } sphere { <0.5, 0.5, 0>, 0.6 } translate <2.4, 1.2, 0> pigment { rgb <0.3, 0.5, 1> } }
merge { object { Wave } box { <-0.4, -0.4, -0.4>, <0.4, 0.4, 0.4> } translate <-2.4, -1.2, 0> pigment { rgb 1 } }
object { Wave clipped_by { sphere { <0, 0, 0>, 0.8 } } translate <0, -1.2, 0> pigment { rgb <1, 1, 0.3> } }
object { Wave inverse rotate 30*x translate <2.4, -1.2, 0> pigment { rgb <1, 0.3, 1> } }
