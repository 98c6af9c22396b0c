// pigment_map: whole pigments (declared, patterned, transformed) blended by an outer pattern.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0, 0> }
light_source { <4, 6, -5> color rgb 1 }
#declare Stripes = pigment { gradient x color_map { [0 rgb <1,1,0>] [0.5 rgb <1,1,0>] [0.5 rgb <0,0,1>] [1 rgb <0,0,1>] } scale 0.2 }
plane { y, -1 pigment { gradient z pigment_map { [0 Stripes] [0.5 rgb 0.3] [1 Stripes] } scale 2 } }
sphere { 0, 1 pigment { bozo turbulence 0.5 pigment_map { [0.3 checker rgb 1, rgb 0 scale 0.2] [0.6 Stripes rotate z*45] [0.8 rgb <1, 0.3, 0.2>] } scale 0.5 } }
