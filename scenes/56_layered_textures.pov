// Layered textures: stones.inc's T_Stone10 and T_Stone24, hand-made layers over each other (transmit,
// filter, each layer's own finish and normal, a mirror layer), a declared stack re-used, and layers over glass.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }
#include "colors.inc"
#include "stones.inc"
camera { location <0, 3, -7.5> look_at <0, 0.6, 0> angle 50 }
light_source { <5, 9, -6> color White }
light_source { <-6, 4, -3> color rgb 0.4 }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.35 } }

// stones.inc: three and four layers of granite, each with transmitting colours
sphere { <-2.4, 1, 1.2>, 1 texture { T_Stone10 } }
box { <-1, 0, -1>, <1, 1.6, 1> texture { T_Stone24 scale 0.5 } rotate y*30 translate <0.1, 0, 2> }

// a red, phong-lit base under blue spots (the rest transmits) with a specular finish and bumps of their own
#declare Spotted =
texture { pigment { color rgb <0.9, 0.15, 0.1> } finish { phong 0.6 phong_size 30 } }
texture { pigment { bozo color_map { [0.45 rgbt <1, 1, 1, 1>] [0.45 rgb <0.1, 0.2, 0.9>] } scale 0.35 }
          normal { bumps 0.6 scale 0.1 } finish { specular 0.8 roughness 0.01 } }
sphere { <2.4, 1, 1.2>, 1 texture { Spotted } rotate y*40 }

// three layers on the object itself: a mirror at the bottom, filtered green stripes, a transmitting top
sphere { <-1.2, 0.7, -1.4>, 0.7
  texture { pigment { color rgb 0.1 } finish { reflection 0.6 phong 1 } }
  texture { pigment { gradient y color_map { [0.5 rgbf <0.2, 1, 0.3, 0.7>] [0.5 rgbt <1, 1, 1, 1>] } scale 0.25 } }
  texture { pigment { radial frequency 8 color_map { [0.3 rgbt <1, 1, 0, 0.6>] [0.3 rgbt <1, 1, 1, 1>] } }
            finish { diffuse 0.8 } }
}

// layers over glass: what every layer lets through is refracted by the interior
sphere { <1.2, 0.7, -1.4>, 0.7
  texture { pigment { color rgbf <0.9, 0.95, 1, 0.9> } finish { specular 0.6 roughness 0.01 } }
  texture { pigment { onion color_map { [0.7 rgbt <1, 1, 1, 1>] [0.7 rgb <1, 0.6, 0.1>] } scale 0.2 } }
  interior { ior 1.4 }
}

// a stack declared once, placed twice, one scaled (its layers move together)
#declare Stack = texture { T_Stone10 } texture { pigment { rgbt <0.2, 0.3, 1, 0.7> } finish { phong 0.4 } }
cylinder { <0, 0, -2.4>, <0, 0.5, -2.4>, 0.5 texture { Stack } }
cylinder { <0, 0, 0>, <0, 0.4, 0>, 0.4 texture { Stack } scale <1, 2, 1> translate <-3.1, 0, -1.8> }
