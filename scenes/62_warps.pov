// Warps (POV-Ray 3.7's warp { }): repeat with offset and flip, black holes (a repeated,
// jittered one among them), the turbulence warp, cylindrical, spherical, toroidal, planar and
// cubic, several in sequence with transforms between them, beside a pigment's own turbulence,
// in a pigment_map entry, in a texture_map pattern and on a checker texture and an image_map.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.6, -12.5> look_at <0, 0, 0> angle 52 }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <6, 3, -8> color rgb 0.35 shadowless }
background { color rgb <0.15, 0.17, 0.2> }

// the floor: a checker repeated in flipped strips, each strip moved up a little
plane { y, -3.1
  pigment { checker color rgb 0.9 color rgb <0.35, 0.4, 0.5> scale 0.5
            warp { repeat x * 1.5 flip x offset <0, 0, 0.25> } rotate 10 * y }
}

// top row: repeat, black holes, turbulence warp, cylindrical
sphere { 0, 0.95
  pigment { checker color rgb 1 color rgb <0.9, 0.15, 0.1> scale 0.2
            warp { repeat y * 0.45 flip <1, 1, 0> offset <0.07, 0, 0> } }
  translate <-3.3, 2.2, 0>
}
sphere { 0, 0.95
  pigment { checker color rgb 1 color rgb <0.1, 0.3, 0.9> scale 0.12
            warp { black_hole <0.2, 0.2, 0.2>, 0.25 falloff 1.5 strength 1.2 repeat <0.6, 0.6, 0.6>
                   turbulence <0.1, 0.1, 0.1> inverse } }
  translate <-1.1, 2.2, 0>
}
sphere { 0, 0.95
  pigment { gradient x color_map { [0 color rgb <0.1, 0.5, 0.1>] [0.5 color rgb 1] [1 color rgb <0.1, 0.5, 0.1>] }
            scale 0.4 warp { turbulence <0.4, 0.2, 0> octaves 3 omega 0.6 lambda 2.5 } }
  translate <1.1, 2.2, 0>
}
sphere { 0, 0.95
  pigment { gradient y color_map { [0 color rgb 0] [0.5 color rgb <0.2, 0.4, 1>] [1 color rgb 1] }
            scale 0.2 warp { cylindrical orientation <0, 1, 1> dist_exp 0.5 } rotate 30 * x }
  translate <3.3, 2.2, 0>
}

// middle row: spherical, toroidal, planar, cubic
sphere { 0, 0.95
  pigment { checker color rgb 1 color rgb <0.8, 0.5, 0> scale <0.125, 0.1, 1> warp { spherical } rotate -20 * y }
  translate <-3.3, 0, 0>
}
sphere { 0, 0.95
  pigment { checker color rgb 1 color rgb <0, 0.5, 0.2> scale <0.1, 0.25, 1> warp { toroidal major_radius 0.6 dist_exp 1 } }
  translate <-1.1, 0, 0>
}
sphere { 0, 0.95
  pigment { checker color rgb 1 color rgb <0.5, 0, 0.5> scale 0.2 warp { planar <1, 1, 0>, 0.3 } }
  translate <1.1, 0, 0>
}
sphere { 0, 0.95
  pigment { checker color rgb 1 color rgb <0.9, 0.6, 0.1> scale 0.05 warp { cubic } rotate <20, 30, 0> }
  translate <3.3, 0, 0>
}

// bottom row: sequences with transforms between, a pigment_map entry, a texture_map pattern,
// a checker texture, an average texture and an image_map
sphere { 0, 0.95
  pigment { marble turbulence 0.5 color_map { [0 color rgb 1] [1 color rgb <0.4, 0, 0>] } scale 0.5
            warp { repeat y * 0.4 flip y } rotate 45 * z warp { turbulence <0.2, 0.1, 0> octaves 2 } }
  translate <-3.3, -2.2, 0>
}
sphere { 0, 0.95
  pigment { bozo turbulence 0.4
            pigment_map { [0.3 checker color rgb 1 color rgb 0 scale 0.1 warp { spherical }] [0.7 color rgb <0, 0.4, 1>] }
            scale 0.5 warp { repeat x * 0.3 offset <0, 0.2, 0> } }
  translate <-1.1, -2.2, 0>
}
sphere { 0, 0.95
  texture { bozo scale 0.3 warp { black_hole 0, 0.5 strength 2 }
            texture_map { [0.4 pigment { color rgb <1, 0.9, 0.2> } finish { phong 0.6 }]
                          [0.6 pigment { checker color rgb 0 color rgb 1 scale 0.05 warp { cylindrical } }
                               normal { bumps 0.5 scale 0.05 }] }
            rotate 20 * y }
  translate <1.1, -2.2, 0>
}
sphere { 0, 0.95
  texture { checker texture { pigment { color rgb <0, 0.8, 0.8> } } texture { pigment { color rgb <0.8, 0, 0.8> } }
            scale 0.1 warp { spherical dist_exp 1 } rotate 15 * x }
  translate <3.3, -2.2, 0>
}
box { <-0.6, -0.6, -0.1>, <0.6, 0.6, 0.1>
  pigment { image_map { png "test.png" } translate -0.5 warp { repeat x * 0.5 flip x } scale 1.2
            warp { black_hole <0, 0, 0>, 0.5 } turbulence 0.1 }
  translate <-5.3, -0.2, 0>
}
sphere { 0, 0.6
  pigment { onion scale 0.2 warp { repeat z * 0.3 } warp { toroidal orientation <1, 0, 0> } rotate 10 * z
            warp { planar } translate 0.1 warp { repeat x * 0.2 flip <1, 1, 1> } }
  translate <5.3, -0.2, 0>
}
sphere { 0, 0.6
  texture { average texture_map { [1 pigment { checker color rgb <1, 0.3, 0> color rgb 1 scale 0.1 }]
                                  [1 pigment { gradient y scale 0.3 } normal { dents 0.8 scale 0.05 }] }
            scale 0.5 warp { spherical } rotate 20 * x }
  translate <5.3, 2.0, 0>
}
