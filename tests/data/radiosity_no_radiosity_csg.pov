// no_radiosity on members of CSG, as POV-Ray's CSG tests its members' flags: the glowing sphere
// merged with the white post is invisible to radiosity (a merge passes over a marked member, in its
// inside tests too: the post's part inside the sphere is seen by sample rays); the red box cut
// by a marked sphere (a difference) and the green intersection with a marked member bleed their
// colours as if unmarked (an intersection or difference heeds no member's flag).
#version 3.7;
global_settings { assumed_gamma 1.0 radiosity { count 60 recursion_limit 2 } }
camera { location <0, 1.5, -3.5> look_at <0, 1.0, 0> angle 60 }
light_source { <1.5, 2.8, -2> rgb 0.3 }
#declare W = finish { diffuse 0.8 ambient 0 }
box { <-2, 0, -4>, <2, 3, 2> inverse pigment { rgb <0.9, 0.85, 0.8> } finish { W } }
merge {
  sphere { <0.9, 0.6, 0.2>, 0.4 pigment { rgb <1, 0.9, 0.6> } finish { emission 2 diffuse 0 } no_radiosity }
  cylinder { <0.9, 0, 0.2>, <0.9, 1.4, 0.2>, 0.15 pigment { rgb 0.9 } finish { W } }
}
sphere { <-0.2, 1.8, 1.0>, 0.3 pigment { rgb <1, 0.9, 0.6> } finish { emission 2 diffuse 0 } }
difference {
  box { <-1.4, 0, 0.2>, <-0.6, 0.9, 1.0> }
  sphere { <-1.0, 0.9, 0.6>, 0.35 no_radiosity }
  pigment { rgb <0.9, 0.3, 0.2> } finish { W }
}
intersection {
  box { <-0.3, 0, -0.8>, <0.3, 0.8, -0.2> no_radiosity }
  sphere { <0, 0.3, -0.5>, 0.5 }
  pigment { rgb <0.3, 0.9, 0.3> } finish { W }
}
