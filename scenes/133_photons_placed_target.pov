// povc: warn-pct=99.5 reason="a photon shot at one placement that meets the other first goes on in povc, where POV-Ray stops it (970 photons stored against 974): 99.73% at 80x60, 99.98% at 160x120; POV-Ray is deterministic here (+WT1 and +WT2 identical)"
// A declared mirror ring (a difference, the photon target) placed twice: each placement is a target
// of its own (before, the first placement's photons all stopped: its hits were taken for the
// second's).  A photon shot at one that meets the other first goes on from it in povc (its hits do
// not tell the placements apart), where POV-Ray stops it: 970 photons stored against 974.
#version 3.7;
global_settings { assumed_gamma 1.0 photons { spacing 0.03 radius 0.25 } }
camera { location <0, 3.2, -5> look_at <0, 0.4, 0> angle 48 }
light_source { <3, 7, -2> color rgb 1.1 }
plane { y, 0 pigment { color rgb <0.9, 0.85, 0.8> } finish { diffuse 0.8 ambient 0.05 } }
#declare Ring = difference {
  cylinder { <0, 0, 0>, <0, 0.5, 0>, 0.5 }
  cylinder { <0, -0.1, 0>, <0, 0.6, 0>, 0.42 }
  pigment { color rgb <0.9, 0.8, 0.6> } finish { ambient 0 diffuse 0.1 reflection 0.8 }
  photons { target reflection on }
}
object { Ring translate <0.9, 0, 0.3> }
object { Ring translate <-0.6, 0, 0.6> }
