// uv_mapping on the other shapes with uv of their own (tracer/uv_coords.py): a sor (its segments,
// base and cap), a lathe (by segment and spline parameter), a bicubic_patch through its
// uv_vectors, an ovus, a declared mesh2 placed twice, and shapes inside an intersection and a
// difference (the kernels report the CSG as the shape hit: povc finds the member again).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4.2, -8> look_at <0, 0.8, 0.5> angle 55 }
light_source { <-6, 12, -9> color rgb 1 }
light_source { <6, 6, -6> color rgb 0.3 shadowless }
background { color rgb <0.3, 0.4, 0.6> }
plane { y, 0 pigment { color rgb 0.75 } }

sor { 7, <0, 0>, <0.8, 0>, <1.0, 0.4>, <0.5, 1.0>, <0.7, 1.6>, <0.6, 2.0>, <0, 2.2>
  pigment { uv_mapping checker color rgb <1, 0.2, 0.1> color rgb 1 scale <0.0625, 0.1, 1> }
  rotate <-30, 20, 0> translate <-3, 0.6, 1.5> }
lathe { cubic_spline 6, <0, -0.2>, <0, 0>, <1, 0.5>, <0.4, 1.2>, <0.8, 2>, <1, 2.5>
  texture { uv_mapping pigment { checker color rgb <0.1, 0.8, 0.2> color rgb 1 scale <0.0625, 0.1, 1> } }
  scale 0.8 rotate x * -30 translate <0, 0.5, 2> }
bicubic_patch { type 1 flatness 0.01 u_steps 3 v_steps 2 uv_vectors <0, 0>, <2, 0>, <2, 1>, <0, 1.5>
  <0, 0, 0>, <1, 1, 0>, <2, -1, 0>, <3, 0, 0>, <0, 1, 1>, <1, 2, 1>, <2, 0, 1>, <3, 1, 1>,
  <0, 0, 2>, <1, 1, 2>, <2, -1, 2>, <3, 0, 2>, <0, 1, 3>, <1, 2, 3>, <2, 0, 3>, <3, 1, 3>
  uv_mapping pigment { checker color rgb <1, 0.9, 0.1> color rgb 0.2 scale <0.125, 0.25, 1> }
  scale 0.6 rotate <-50, 20, 0> translate <1.8, 1, 1.8> }
ovus { 1, 0.6 uv_mapping pigment { checker color rgb <0.1, 0.2, 1> color rgb 1 scale <0.0625, 0.125, 1> }
  scale 0.7 rotate <20, 30, 10> translate <3.2, 0, -0.5> }

#declare Card = mesh2 {
  vertex_vectors { 4, <-0.6, 0, 0>, <0.6, 0, 0>, <0.6, 1.2, 0>, <-0.6, 1.2, 0> }
  uv_vectors { 4, <0, 0>, <1, 0>, <1, 1>, <0, 1> }
  face_indices { 2, <0, 1, 2>, <0, 2, 3> }
}
object { Card uv_mapping texture { pigment { radial frequency 6 color_map { [0.5 color rgb <1, 0.6, 0.1>]
                                                                          [0.5 color rgb <0.5, 0.1, 0.4>] }
                                             rotate x * 90 translate <0.5, 0.5, 0> }
                                   normal { uv_mapping bumps 0.8 scale 0.05 } }
         rotate y * 25 translate <-1.6, 0, -0.8> }
object { Card texture { uv_mapping pigment { checker color rgb <0, 0.5, 0.3> color rgb 1 scale 0.25 }
                        normal { bumps 0.5 scale 0.08 } }
         rotate y * -35 translate <-0.2, 0, -1.8> }

intersection { sphere { 0, 1 } box { -0.8, 0.8 rotate y * 20 }
  pigment { uv_mapping checker color rgb <1, 0.3, 0.6> color rgb 1 scale <0.0625, 0.125, 1> }
  scale 0.7 rotate <-20, 30, 0> translate <1.4, 0.6, -1.8> }
difference { box { -0.6, 0.6 } cylinder { -2 * z, 2 * z, 0.3 }
  uv_mapping pigment { checker color rgb <0.2, 0.2, 0.9> color rgb 1 scale 0.05 }
  rotate <20, 30, 0> translate <-3.2, 0.7, -1.2> }
