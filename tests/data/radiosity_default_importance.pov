// #default { radiosity { importance } }: POV-Ray keeps one default, the last one set.  Top-level
// objects without an importance (the room, the glowing sphere) and sample rays that meet nothing
// take the last (0.4); the members of a CSG placed while the default was 0.2 (the red union) take
// that, of one placed before any default (the blue union) 1.
#version 3.7;
global_settings { assumed_gamma 1.0 radiosity { count 60 recursion_limit 2 } }
camera { location <0, 1.5, -3.5> look_at <0, 1.0, 0> angle 60 }
#declare W = finish { diffuse 0.8 ambient 0 }
union {
  box { <0.3, 0, 0.8>, <0.9, 1.0, 1.4> }
  cylinder { <0.6, 1.0, 1.1>, <0.6, 1.6, 1.1>, 0.15 }
  pigment { rgb <0.2, 0.4, 0.9> } finish { W }
}
#default { radiosity { importance 0.2 } }
union {
  box { <-1.2, 0, 0.2>, <-0.4, 0.9, 1.0> }
  sphere { <-0.8, 1.1, 0.6>, 0.2 }
  pigment { rgb <0.9, 0.3, 0.2> } finish { W }
}
#default { radiosity { importance 0.4 } }
box { <-2, 0, -4>, <2, 3, 2> inverse pigment { rgb <0.9, 0.85, 0.8> } finish { W } }
sphere { <0.6, 0.6, 0>, 0.4 pigment { rgb <1, 0.9, 0.6> } finish { emission 2 diffuse 0 } }
