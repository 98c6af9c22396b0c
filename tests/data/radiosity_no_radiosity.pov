// no_radiosity: objects radiosity's sample rays pass through.  The room of radiosity_glow.pov lit
// by two glowing spheres; the right one is invisible to radiosity (it lights nothing, only the
// camera sees it), and so is the red box in front of the left one (it casts no radiosity shadow and
// bleeds no red, but is lit and seen as usual); the blue box (a union's member) too.
#version 3.7;
global_settings { assumed_gamma 1.0 radiosity { count 60 recursion_limit 2 } }
camera { location <0, 1.5, -3.5> look_at <0, 1.0, 0> angle 60 }
light_source { <1.5, 2.8, -2> rgb 0.3 }
#declare W = finish { diffuse 0.8 ambient 0 }
box { <-2, 0, -4>, <2, 3, 2> inverse pigment { rgb <0.9, 0.85, 0.8> } finish { W } }
box { <-1.2, 0, 0.2>, <-0.4, 0.9, 1.0> pigment { rgb <0.9, 0.3, 0.2> } finish { W } no_radiosity }
sphere { <-0.8, 1.5, 0.6>, 0.35 pigment { rgb <1, 0.9, 0.6> } finish { emission 2 diffuse 0 } }
sphere { <0.9, 0.5, 0>, 0.4 pigment { rgb <0.6, 0.9, 1> } finish { emission 2 diffuse 0 } no_radiosity }
union {
  box { <0.2, 0, 0.8>, <0.8, 1.2, 1.4> pigment { rgb <0.2, 0.4, 0.9> } no_radiosity }
  cylinder { <-1.6, 0, -0.8>, <-1.6, 1.4, -0.8>, 0.2 pigment { rgb 0.9 } }
  finish { W }
}
