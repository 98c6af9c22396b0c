// Pigment functions and the function pattern: a pigment read as numbers (F(x, y, z).red, .gray,
// .hf ...), float and pattern functions as patterns, and the woods scenes' gamma-correcting average.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -6> look_at <0, 0.3, 0> }
light_source { <4, 8, -6> color rgb 1 }
light_source { <-6, 4, -3> color rgb 0.4 shadowless }

// the woods scenes' macro: each channel of a pigment raised to a power, put back together
#macro Correct_Pigment_Gamma(Orig_Pig, New_G)
  #local Correct_Pig_fn = function { pigment { Orig_Pig } }
  pigment { average pigment_map {
    [function { pow(Correct_Pig_fn(x, y, z).x, New_G) } color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [function { pow(Correct_Pig_fn(x, y, z).y, New_G) } color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [function { pow(Correct_Pig_fn(x, y, z).z, New_G) } color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
  } }
#end

#declare Wood = pigment { wood turbulence 0.05 color_map { [0 rgb <0.9, 0.6, 0.3>] [0.7 rgb <0.5, 0.25, 0.1>] [1 rgb <0.9, 0.6, 0.3>] } scale 0.15 rotate x * 80 }
#declare Blobs = function { pigment { bozo color_map { [0 rgb 0] [1 rgb <1, 0.5, 0>] } scale 0.3 } }
#declare Rings = function { sqrt(x * x + z * z) * 2 }          // above 1 it wraps: rings
#declare Tint = function { pigment { gradient y color_map { [0 rgbft <0.2, 0.9, 0.4, 0.5, 0.3>] [1 rgbft <1, 0.1, 0.6, 0.1, 0.7>] } } }

// the floor: a plain float function as a pattern, its values above 1 wrapped
plane { y, -1
  pigment { function { Rings(x, y, z) } color_map { [0 rgb <0.3, 0.3, 0.35>] [0.5 rgb <0.8, 0.8, 0.7>] [1 rgb <0.3, 0.3, 0.35>] } }
}
// red of a pigment function, as a pattern
sphere { <-2.4, 0, 0>, 0.9 pigment { function { Blobs(x, y, z).red } color_map { [0 rgb <0, 0, 0.4>] [1 rgb <1, 1, 0.8>] } } }
// gamma-corrected wood
sphere { <-0.8, 0, 0>, 0.9 Correct_Pigment_Gamma(pigment { Wood }, 2.2) }
// grey, green, blue and hf of pigment functions mixed in one float function, in a pigment_map
sphere { <0.8, 0, 0>, 0.9
  pigment { function { 0.5 * Blobs(x, y, z).gray + Tint(x, y, z).green * 0.5 }
    pigment_map { [0 rgb <0.1, 0.2, 0.6>] [0.5 Wood] [1 bozo scale 0.1 color_map { [0 rgb 1] [1 rgb <1, 0, 0>] }] } }
}
// filter (.t), transmit and hf, in a texture_map
sphere { <2.4, 0, 0>, 0.9
  texture { function { Tint(x, y, z).t + Tint(x, y, z).transmit * 0.5 + Blobs(x, y, z).hf * 0.3 }
    texture_map {
      [0.3 pigment { rgb <0.9, 0.8, 0.2> } finish { phong 0.8 }]
      [0.9 pigment { checker rgb 0.1, rgb 1 scale 0.2 }]
    }
    scale 0.8 }
}
// a pigment function's colour in an ordinary expression, a pattern function's value as a pattern
#declare C = Tint(0, 0.25, 0);
#declare Wavy = function { pattern { gradient x scale 0.5 turbulence 0.3 triangle_wave } }
box { <-3.2, -1, -2.1>, <3.2, -0.8, -1.8>
  pigment { function { Wavy(x, y, z) * 0.7 + 0.3 * Wavy(x * 3, y, z) } color_map { [0 rgb <C.red, C.green, C.blue>] [1 rgb 1] } }
}
