// light_group with a photons { } block of its own: POV-Ray promotes the block to the group's
// members, as a union's, and links the members to the scene one by one, each a target of its own
// (the mirror sphere's and cylinder's caustics).  In the group without global_lights the global
// light shoots no photons at the plain mirror box (POV-Ray 3.7 marks its plain members so).
// povc: warn-pct=99.5 reason="POV-Ray's photon map here depends on the order its threads shoot (its +WT1 and +WT2 images agree on 99.85% of pixels at 160x120); povc against it 99.77-99.87%"
#version 3.7;
global_settings { assumed_gamma 1.0 photons { spacing 0.03 radius 0.25 } }
camera { location <0, 3.2, -5> look_at <0, 0.4, 0> angle 48 }
light_source { <3, 7, -2> color rgb 1.1 }
plane { y, 0 pigment { color rgb <0.9, 0.85, 0.8> } finish { diffuse 0.8 ambient 0.05 } }
#declare Mirror = texture { pigment { color rgb <0.8, 0.85, 0.9> } finish { ambient 0 diffuse 0.1 reflection 0.8 } }
light_group {
  light_source { <-3, 4, -3> color rgb <0.3, 0.3, 0.4> }
  sphere { <-0.9, 0.6, 0.4>, 0.6 texture { Mirror } }
  cylinder { <0.8, 0, 0.6>, <0.8, 1.2, 0.6>, 0.4 texture { Mirror } }
  global_lights on
  photons { target reflection on }
}
light_group {
  light_source { <2, 5, -4> color rgb 0.3 }
  box { <-0.3, 0, -1.6>, <0.3, 0.6, -1.0> rotate y*30 texture { Mirror } }
  photons { target reflection on }
}
