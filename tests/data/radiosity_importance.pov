// radiosity importance: the share of a new sample's rays that may end on an object.  The room of
// radiosity_glow.pov with the walls at importance 0.6, the red box at 0.3 (set on a union holding
// it, which its members take) and the glowing sphere at the default 1.
#version 3.7;
global_settings { assumed_gamma 1.0 radiosity { count 60 recursion_limit 2 } }
camera { location <0, 1.5, -3.5> look_at <0, 1.0, 0> angle 60 }
#declare W = finish { diffuse 0.8 ambient 0 }
box { <-2, 0, -4>, <2, 3, 2> inverse pigment { rgb <0.9, 0.85, 0.8> } finish { W } radiosity { importance 0.6 } }
union {
  box { <-1.2, 0, 0.2>, <-0.4, 0.9, 1.0> }
  sphere { <-0.8, 1.1, 0.6>, 0.2 }
  pigment { rgb <0.9, 0.3, 0.2> } finish { W }
  radiosity { importance 0.3 }
}
sphere { <0.6, 0.6, 0>, 0.4 pigment { rgb <1, 0.9, 0.6> } finish { emission 2 diffuse 0 } }
