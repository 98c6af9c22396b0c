// What POV-Ray's quality levels (+Q0 .. +Q11) each leave out: reflection, refraction,
// pattern pigments with quick colours, a bump normal, shadows and an area light.
// tests/test_quality_levels.py renders it at every level, in POV-Ray and povc.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.6, -4.2> look_at <0, 0.3, 0> angle 50 }
light_source { <3, 5, -4> color rgb 0.9
               area_light <1.2, 0, 0>, <0, 0, 1.2>, 4, 4 adaptive 1 }
light_source { <-4, 3, -2> color rgb 0.3 }
background { color rgb <0.2, 0.3, 0.5> }
// the floor: a checker of plain colours, its quick colour a grey
plane { y, -0.5
        pigment { checker color rgb 0.9 color rgb 0.2 scale 0.5 quick_color rgb 0.5 } }
// a mirror ball with a marbled pigment (its quick colour a red) and highlights
sphere { <-1.0, 0.3, 0.3>, 0.8
         pigment { marble turbulence 0.5 color_map { [0 rgb <0.8, 0.2, 0.1>] [1 rgb <1, 0.9, 0.3>] }
                   quick_color rgb <0.9, 0.1, 0.1> }
         finish { reflection 0.35 specular 0.5 } }
// glass: refracted at 6 and up, its own (opaque) part only below
sphere { <0.9, 0.3, -0.2>, 0.6 pigment { color rgbf <0.9, 1, 0.9, 0.85> }
         finish { specular 0.6 } interior { ior 1.5 } }
// a bumpy box: its normal pattern is left out below 8; no quick colour (shown as it is)
box { <-0.4, -0.5, 0.8>, <0.4, 0.3, 1.6> rotate y*20
      pigment { bozo color_map { [0 rgb <0.2, 0.4, 0.9>] [1 rgb <0.9, 0.9, 1>] } scale 0.3 }
      normal { bumps 0.6 scale 0.1 } }
