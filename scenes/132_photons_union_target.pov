// A mirror union as a photon target, its texture on the union: POV-Ray splits the union (its
// members become objects of the scene, each wearing the union's texture and taking its photons
// block), so each member is a target of its own, shot at its own bounding sphere; the sphere's
// and the cylinder's caustics land on the floor.
// povc: fail-pct=99.0 warn-pct=99.0 reason="POV-Ray's photon map here depends on the order its threads shoot: three of its own renders at 80x60 agree on 99.77-99.98% of pixels with each other; povc against its +WT1 render 99.85%"
#version 3.7;
global_settings { assumed_gamma 1.0 photons { spacing 0.03 radius 0.25 } }
camera { location <0, 3.2, -5> look_at <0, 0.4, 0> angle 48 }
light_source { <3, 7, -2> color rgb 1.1 }
plane { y, 0 pigment { color rgb <0.9, 0.85, 0.8> } finish { diffuse 0.8 ambient 0.05 } }
union {
  sphere { <-0.8, 0.6, 0.5>, 0.6 }
  cylinder { <0.8, 0, 0.5>, <0.8, 1.2, 0.5>, 0.4 }
  pigment { color rgb <0.8, 0.85, 0.9> } finish { ambient 0 diffuse 0.1 reflection 0.8 }
  photons { target reflection on }
}
