// The shape items of issue 16's last part: a blob whose components carry their own textures
// (blended by their field weights, the untextured ones showing the blob's), a height field
// from a GIF (palette indices) clipped by a sphere, one from Fractint's pot file mtmand.pot,
// a cylinder clipped by a height field, a julia fractal cut by a box (intersection), and a
// double_illuminate disc and polygon (a union) lit from behind beside a plain disc.
// povc: warn-pct=99.5 reason="the julia fractal cut by the box: 4 pixels in its crevices, where the march meets the surface within its precision, differ by up to 78/255; 2 more by 5-12/255 in front (99.875% at 80x60, 99.87% at 160x120; without the julia 99.94%)"
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.2, -7> look_at <0, 0.6, 0> angle 50 }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <3, 2, 8> color rgb <0.7, 0.7, 0.6> }
background { rgb <0.15, 0.2, 0.3> }
plane { y, -0.6 pigment { checker rgb 0.4 rgb 0.6 } }

blob { threshold 0.6
  sphere { <-0.6, 0, 0>, 1.0, 1 texture { pigment { rgb <1, 0.2, 0.1> } finish { phong 0.5 } } }
  sphere { <0.6, 0, 0>, 1.0, 1 pigment { checker rgb <0.1, 0.3, 1> rgb 1 scale 0.25 } scale <1, 1.3, 1> }
  cylinder { <0, -0.8, 0>, <0, 0.9, 0.2>, 0.45, 1 }
  pigment { rgb <0.2, 0.9, 0.2> }
  rotate y * 20 translate <-2.6, 0.3, 0>
}

height_field { gif "hf_index.gif" smooth translate <-0.5, 0, -0.5> scale <2, 0.8, 2>
  clipped_by { sphere { 0, 0.9 } }
  pigment { gradient y colour_map { [0 rgb <0.2, 0.3, 1>] [1 rgb <1, 0.6, 0.2>] } scale 0.8 }
  translate <0, -0.5, -1.4> }

height_field { pot "mtmand.pot" water_level 0.05 translate <-0.5, 0, -0.5> scale <1.8, 0.6, 1.4>
  pigment { rgb <0.9, 0.85, 0.7> } rotate y * -20 translate <2.0, -0.55, -2.0> }

cylinder { <0, -1, 0>, <0, 2, 0>, 0.45
  clipped_by { height_field { gif "hf_index.gif" translate <-0.5, 0, -0.5> scale <1.2, 1.2, 1.2> } }
  pigment { rgb <0.8, 0.5, 0.3> } translate <3.0, -0.6, 1.4> }

intersection {
  julia_fractal { <-0.083, 0.0, -0.83, -0.025> quaternion sqr max_iteration 6 precision 15 }
  box { <-2, -2, -2>, <2, 2, 0.1> pigment { rgb <1, 0.9, 0.3> } }
  pigment { rgb <0.7, 0.4, 0.9> }
  scale 0.9 rotate <0, 150, 0> translate <1.3, 0.9, 0.6>
}

union { disc { 0, z, 0.6 } polygon { 5, <-0.6, -0.6>, <0.6, -0.6>, <0.6, -0.9>, <-0.6, -0.9>, <-0.6, -0.6> }
  pigment { rgb <1, 1, 0.6> } double_illuminate rotate y * 10 translate <-0.5, 0.5, 1.6> }
disc { 0, z, 0.6 pigment { rgb <1, 1, 0.6> } rotate y * -10 translate <-1.9, 0.5, 2.2> }
