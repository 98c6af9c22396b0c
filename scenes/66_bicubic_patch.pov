// povc: warn-pct=99.5 reason="povc crosses the patch's triangles with its mesh test, not bezier.cpp's own: 0.1-0.2% of pixels, on triangle edges, differ (99.81% at 80x60, 99.91% at 320x240)"
// Bicubic patches: a saddle of type 1 cut to flatness 0.02, the same control points as type 0
// with no flatness (u_steps and v_steps alone), a coarse patch of one piece (u_steps 0), a patch
// squashed by a non-uniform scale (POV-Ray measures flatness after moving the points), a
// declared patch placed twice by object { }, a patch of type only (no steps), and a patch inside a
// rotated union, with uv_vectors (which change nothing without uv_mapping).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.3, 0> angle 52 }
light_source { <-6, 10, -7> color rgb 1 }
light_source { <7, 5, -4> color rgb 0.35 }
plane { y, -1.2 pigment { checker color rgb 0.8 color rgb 0.5 } }

#declare Saddle = bicubic_patch { type 1 flatness 0.02 u_steps 4 v_steps 4,
  <0, 0, 2>, <1, 0, 0>, <2, 0, 0>, <3, 0, -2>,
  <0, 1, 0>, <1, 1, 0>, <2, 1, 0>, <3, 1, 0>,
  <0, 2, 0>, <1, 2, 0>, <2, 2, 0>, <3, 2, 0>,
  <0, 3, 2>, <1, 3, 0>, <2, 3, 0>, <3, 3, -2>
  translate <-1.5, -1.5, 0>
}

object { Saddle scale 0.6 rotate <70, 20, 0> translate <-3, 0.3, 0.5>
  pigment { checker color rgb <0.9, 0.2, 0.1> color rgb 1 scale 0.25 } finish { phong 0.8 } }

bicubic_patch { type 0 u_steps 3 v_steps 5
  <0, 0, 2> <1, 0, 0> <2, 0, 0> <3, 0, -2>
  <0, 1, 0> <1, 1, 0> <2, 1, 0> <3, 1, 0>
  <0, 2, 0> <1, 2, 0> <2, 2, 0> <3, 2, 0>
  <0, 3, 2> <1, 3, 0> <2, 3, 0> <3, 3, -2>
  translate <-1.5, -1.5, 0> scale 0.6 rotate <70, -20, 0> translate <0, 0.3, 0.5>
  pigment { color rgb <0.2, 0.5, 0.9> } finish { specular 0.6 roughness 0.02 }
}

// one piece: two triangles over the corners
bicubic_patch { type 1 u_steps 0 v_steps 0 flatness 0
  <0, 0, 0> <1, 1, 0> <2, 1, 0> <3, 0, 0>
  <0, 1, 1> <1, 2, 1> <2, 2, 1> <3, 1, 1>
  <0, 1, 2> <1, 2, 2> <2, 2, 2> <3, 1, 2>
  <0, 0, 3> <1, 1, 3> <2, 1, 3> <3, 0, 3>
  scale <0.5, 0.5, 0.5> translate <2, -1.1, 1.5>
  pigment { color rgb <0.3, 0.8, 0.3> }
}

// a dome squashed flat by a non-uniform scale, cut where its points land
bicubic_patch { type 1 flatness 0.05 u_steps 6 v_steps 6
  <-1.5, 0, -1.5> <-0.5, 0, -1.5> <0.5, 0, -1.5> <1.5, 0, -1.5>
  <-1.5, 0, -0.5> <-0.5, 2, -0.5> <0.5, 2, -0.5> <1.5, 0, -0.5>
  <-1.5, 0, 0.5> <-0.5, 2, 0.5> <0.5, 2, 0.5> <1.5, 0, 0.5>
  <-1.5, 0, 1.5> <-0.5, 0, 1.5> <0.5, 0, 1.5> <1.5, 0, 1.5>
  scale <1, 0.6, 0.7> translate <3.2, -0.4, -0.8>
  pigment { gradient y color_map { [0 color rgb <1, 0.8, 0.2>] [1 color rgb <0.8, 0.2, 0.6>] } scale 0.7 }
  finish { phong 0.5 }
}

// a patch of default steps: type only
bicubic_patch { type 0
  <0, 0, 0> <1, 0.8, 0> <2, 0.8, 0> <3, 0, 0>
  <0, 0, 1> <1, 0.8, 1> <2, 0.8, 1> <3, 0, 1>
  <0, 0, 2> <1, 0.8, 2> <2, 0.8, 2> <3, 0, 2>
  <0, 0, 3> <1, 0.8, 3> <2, 0.8, 3> <3, 0, 3>
  scale 0.5 translate <-3.8, -1.15, -2.6>
  pigment { color rgb <0.95, 0.6, 0.3> }
}

union {
  object { Saddle }
  bicubic_patch { type 1 flatness 0.01 u_steps 3 v_steps 3 uv_vectors <0, 0>, <1, 0>, <1, 1>, <0, 1>
    <0, 0, 0> <1, 0, 0.5> <2, 0, 0.5> <3, 0, 0>
    <0, 1, 0.5> <1, 1, 1> <2, 1, 1> <3, 1, 0.5>
    <0, 2, 0.5> <1, 2, 1> <2, 2, 1> <3, 2, 0.5>
    <0, 3, 0> <1, 3, 0.5> <2, 3, 0.5> <3, 3, 0>
    translate <-1.5, -1.5, 1.5>
  }
  pigment { color rgb <0.85, 0.85, 0.9> } finish { reflection 0.15 phong 0.9 }
  scale 0.45 rotate <-20, 30, 0> translate <0.2, -0.4, -2.6>
}
