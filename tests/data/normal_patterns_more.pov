// More normal patterns than scenes/63_normals.pov: pigment_pattern, function, spiral2, brick and hexagon
// with a normal per block, cells, cylindrical, boxed, turbulent waves, dents with a normal_map, Perlin
// granite, planar, spherical, crackle, triangular, and no_bump_scale under a non-uniform scale.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -11> look_at <0, 0, 0> angle 40 }
light_source { <-6, 8, -10> color rgb 1 }
#declare Base = texture { pigment { color rgb 0.8 } finish { phong 0.5 phong_size 40 } }
#macro Ball(Col, Row, Nrm)
  sphere { <(Col - 2) * 1.25, (1.5 - Row) * 1.25, 0>, 0.55 texture { Base normal { Nrm } } }
#end
Ball(0, 0, normal { pigment_pattern { bozo scale 0.2 } 1.0 })
Ball(1, 0, normal { function { sin(x * 10) * 0.5 + 0.5 } 0.6 })
Ball(2, 0, normal { spiral2 4 0.8 scale 0.3 })
Ball(3, 0, normal { brick normal { bumps 0.6 scale 0.05 } normal { ripples 0.9 } scale 0.1 })
Ball(4, 0, normal { cells 0.8 scale 0.2 })
Ball(0, 1, normal { cylindrical 1.5 frequency 5 scale 0.5 })
Ball(1, 1, normal { boxed 1.5 sine_wave frequency 4 scale 0.5 })
Ball(2, 1, normal { waves 0.6 turbulence 0.3 scale 0.3 })
Ball(3, 1, normal { dents 1 scale 0.3 normal_map { [0 bumps 1 scale 0.1] [1 quilted 1] } })
Ball(4, 1, normal { granite 0.6 noise_generator 3 scale 0.6 })
Ball(0, 2, normal { planar 1 frequency 3 rotate 40*x })
Ball(1, 2, normal { spherical 1 scallop_wave frequency 4 })
Ball(2, 2, normal { crackle 1.5 form <1, 0, 0> metric 1 scale 0.3 })
Ball(3, 2, normal { triangular 0.5 scale 0.2 })
Ball(4, 2, normal { hexagon normal { wrinkles 1 scale 0.1 } normal { bozo 2 scale 0.1 } normal { facets size 0.05 } scale 0.2 })
object { sphere { 0, 0.55 texture { Base normal { bozo 1 no_bump_scale scale 0.3 } } } scale <2, 0.6, 1> translate <-2.5, -1.9, 0> }
object { sphere { 0, 0.55 texture { Base normal { bozo 1 scale 0.3 } } } scale <2, 0.6, 1> translate <0, -1.9, 0> }
object { sphere { 0, 0.55 texture { Base normal { marble 1 turbulence 0.5 scale 0.3 } } } scale <2, 0.6, 1> rotate 20*z translate <2.5, -1.9, 0> }
plane { z, 1 pigment { color rgb 0.3 } }
