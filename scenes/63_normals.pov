// Normal patterns: every kind of POV-Ray's normal perturbation on a grid of spheres.
// Row 1: the patterns with their own normal function (ripples, waves, facets, quilted, wrinkles).
// Rows 2-3: POV-Ray's general method (the pattern's value sampled around the point) for
// ordinary patterns, with wave types, frequency, phase, turbulence and transforms.
// Row 4: slope_map, normal_map, average, a tiling, poly_wave with no_bump_scale and accuracy.
#version 3.7;
global_settings { assumed_gamma 1.0 number_of_waves 6 }

camera { location <0, 0, -11> look_at <0, 0, 0> angle 40 }
light_source { <-6, 8, -10> color rgb 1 }
light_source { <7, -2, -6> color rgb 0.35 }

#declare Base = texture {
  pigment { color rgb <0.85, 0.8, 0.7> }
  finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 40 }
}
#macro Ball(Col, Row, Nrm)
  sphere { <(Col - 2) * 1.25, (1.5 - Row) * 1.25, 0>, 0.55
    texture { Base normal { Nrm } }
  }
#end

Ball(0, 0, normal { ripples 0.6 frequency 4 scale 0.5 })
Ball(1, 0, normal { waves 0.7 frequency 3 phase 0.2 scale 0.4 })
Ball(2, 0, normal { facets size 0.15 })
Ball(3, 0, normal { quilted 0.8 control0 0.3 control1 0.9 scale 0.3 })
Ball(4, 0, normal { facets coords 0.6 size 0.2 })

Ball(0, 1, normal { leopard 1.2 scale 0.15 })
Ball(1, 1, normal { marble 0.8 turbulence 0.6 scale 0.5 })
Ball(2, 1, normal { gradient x 0.7 sine_wave frequency 3 rotate 30*z })
Ball(3, 1, normal { onion 0.9 triangle_wave scale 0.4 translate <0.2, 0.1, 0> })
Ball(4, 1, normal { bozo 1.0 scale 0.25 })

Ball(0, 2, normal { crackle 1.0 scale 0.3 })
Ball(1, 2, normal { agate 0.4 scale 0.6 })
Ball(2, 2, normal { spotted 0.6 frequency 2 phase 0.3 scale 0.3 })
Ball(3, 2, normal { wood 0.6 scallop_wave scale 0.2 rotate 90*x })
Ball(4, 2, normal { radial 0.8 cubic_wave frequency 8 })

Ball(0, 3, normal { gradient y 0.8 scale 0.3
  slope_map { [0 <0, 1>] [0.5 <1, 0>] [1 <0, -1>] } })
Ball(1, 3, normal { gradient x scale 0.5
  normal_map { [0.3 bumps 0.6 scale 0.1] [0.7 ripples 0.8 frequency 5] } })
Ball(2, 3, normal { average
  normal_map { [1 gradient x 1.5 scallop_wave scale 0.2] [2 gradient y 1.5 triangle_wave scale 0.25] } })
Ball(3, 3, normal { hexagon 0.5 scale 0.2 })
Ball(4, 3, normal { granite 0.4 poly_wave 2 accuracy 0.01 no_bump_scale scale <0.8, 0.5, 1> })

plane { z, 1 pigment { color rgb 0.3 } }
