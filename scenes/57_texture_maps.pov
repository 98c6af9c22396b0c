// texture_map and average: a pattern choosing whole textures (each with its own finish, normal and layers),
// blended between entries; textures and pigments averaged by weight.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
#include "stones.inc"
camera { location <0, 3, -7.5> look_at <0, 0.6, 0> angle 50 }
light_source { <5, 9, -6> color White }
light_source { <-6, 4, -3> color rgb 0.4 }

#declare Shiny = texture { pigment { rgb <0.9, 0.7, 0.2> } finish { phong 0.8 reflection 0.3 } }
#declare Matte = texture { pigment { rgb <0.2, 0.3, 0.8> } normal { bumps 0.8 scale 0.15 } finish { diffuse 0.8 } }

// the floor: sharp and blended gradient steps between textures, the map scaled (its entries follow)
plane { y, 0
  texture { gradient x
    texture_map { [0.3 pigment { checker rgb 0.9, rgb 0.3 scale 0.5 }] [0.5 Matte] [0.5 Shiny] [0.8 Shiny]
                  [0.8 pigment { rgb <0.3, 0.6, 0.3> }] }
    scale 3 }
}

// turbulence in the map's pattern: its entries see the warped point too
sphere { <-2.4, 1, 1.2>, 1
  texture { bozo turbulence 0.4 scale 0.4
    texture_map { [0.4 Shiny] [0.6 Matte] } }
}

// layered entries: stones.inc's T_Stone10 beside a transmitting layer stack
sphere { <0, 1, 2>, 1
  texture { marble turbulence 0.6 rotate z*30
    texture_map { [0.2 T_Stone10] [0.5 T_Stone10]
                  [0.7 pigment { rgb <0.8, 0.2, 0.1> } finish { specular 0.7 roughness 0.02 }] } }
}

// an average of three textures (their weights 1, 2, 1), one a map itself
sphere { <2.4, 1, 1.2>, 1
  texture { average
    texture_map { [1 Shiny] [2 Matte]
                  [1 gradient y texture_map { [0 pigment { rgb <1, 0, 0> }] [1 pigment { rgb <0, 1, 0> }] } ] }
    rotate y*20 }
}

// an average pigment
sphere { <-1.2, 0.7, -1.4>, 0.7
  pigment { average pigment_map { [1 rgb <1, 0, 0>] [1 checker rgb <0, 0, 1>, rgb 1 scale 0.25] [2 bozo scale 0.2] } }
  finish { phong 0.5 }
}

// a map on a transparent object: its entries' filter and transmit, refracted by the interior
sphere { <1.2, 0.7, -1.4>, 0.7
  texture { radial frequency 6
    texture_map { [0.5 pigment { rgbf <0.7, 1, 0.8, 0.8> } finish { specular 0.6 }]
                  [0.5 pigment { rgb <0.9, 0.4, 0.1> }] } }
  interior { ior 1.3 }
}

// checker with two textures, and an average whose weights are left out (1 each)
box { <-0.5, 0, -0.5>, <0.5, 0.6, 0.5>
  texture { checker texture { Shiny } texture { Matte } scale 0.25 }
  rotate y*25 translate <-2.3, 0, -2.8> }
box { <-0.5, 0, -0.5>, <0.5, 0.6, 0.5>
  texture { average texture_map { [Shiny] [pigment { rgb <0.1, 0.8, 0.3> }] } }
  translate <0, 0, -2.6> }
