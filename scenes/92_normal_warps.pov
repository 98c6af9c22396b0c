// Warps in normals (POV-Ray 3.7's warp { } inside normal { }): the point goes through the
// warps as a pigment's does, the normal is turned by the transforms alone.
// Row 1: turbulence warps on quilted, granite, bumps and wrinkles (the kernel's own kinds
// go to the numpy path once warped), a transform before and after the warp.
// Row 2: repeat with flip and offset, a black hole, cylindrical and spherical warps.
// Row 3: a warp in a normal_map entry and on the map itself, an average's entries warped,
// a slope_map pattern with two warps and a rotation between them, a warped bump_size 0 entry.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -11> look_at <0, 0, 0> angle 40 }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <7, -2, -6> color rgb 0.35 }

#declare Base = texture {
  pigment { color rgb <0.85, 0.8, 0.7> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 40 }
}
#macro Ball(Col, Row, Nrm)
  sphere { <(Col - 1.5) * 1.6, (1 - Row) * 1.6, 0>, 0.7
    texture { Base normal { Nrm } }
  }
#end

Ball(0, 0, normal { quilted 0.6 scale 0.15 warp { turbulence 0.3 octaves 2 } })
Ball(1, 0, normal { granite 0.4 warp { turbulence 1 } scale 0.6 })
Ball(2, 0, normal { bumps 0.8 scale 0.2 warp { turbulence <0.5, 0.2, 0.1> omega 0.6 lambda 2.5 } rotate 30 * z })
Ball(3, 0, normal { wrinkles 0.7 scale <0.4, 0.1, 0.4> warp { turbulence 0.2 } rotate 45 * x scale 1.5 })

Ball(0, 1, normal { gradient x 0.8 triangle_wave scale 0.3 warp { repeat y * 0.3 flip x offset <0.1, 0, 0> } })
Ball(1, 1, normal { dents 1.5 scale 0.12 warp { black_hole <0.2, 0.3, -0.5>, 0.5 falloff 2 strength 1.5 } })
Ball(2, 1, normal { radial 0.6 frequency 8 sine_wave warp { cylindrical orientation y } scale 0.5 rotate 20 * x })
Ball(3, 1, normal { ripples 0.6 frequency 3 warp { spherical } scale <1, 0.5, 1> })

Ball(0, 2, normal { gradient x normal_map { [0 bumps 0.7 scale 0.1 warp { turbulence 0.4 }] [1 dents 0.5 scale 0.2] }
                    scale 0.35 warp { turbulence 0.1 } })
Ball(1, 2, normal { average normal_map { [1 waves 0.6 frequency 4 warp { turbulence 0.3 }]
                                         [1 wrinkles 0.5 scale 0.3 warp { repeat x * 0.4 }] } })
Ball(2, 2, normal { spotted 1 slope_map { [0 <0, 1>] [0.5 <1, 0>] [1 <0, -1>] } scale 0.4
                    warp { turbulence 0.3 } rotate 40 * y warp { planar } scale 0.8 })
Ball(3, 2, normal { leopard 3 scale 0.1 warp { toroidal major_radius 0.5 } rotate 90 * x
                    warp { turbulence 0.2 octaves 3 } })
