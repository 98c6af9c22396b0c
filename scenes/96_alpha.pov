// What POV-Ray's alpha channel (+UA) holds: a transparent background (partly, and seen whole in
// a mirror), glass and filtering spheres, a transmitting checker, a bright highlight on a
// transparent surface (its alpha raised), and a texture map. tests/test_alpha.py renders it
// with +UA in POV-Ray and povc and compares all four channels of the files.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.2, -4> look_at <0, 0.3, 0> }
light_source { <3, 5, -4> color rgb 1 }
background { rgbt <0.2, 0.3, 0.5, 0.6> }
sphere { <-1.3, 0.3, 0>, 0.6 pigment { rgb <0.8, 0.2, 0.1> } finish { reflection 0.4 specular 0.5 } }
sphere { <0, 0.3, 0>, 0.6 pigment { rgbf <0.3, 1, 0.3, 0.8> } finish { specular 0.8 } interior { ior 1.4 } }
sphere { <1.3, 0.3, 0>, 0.6 pigment { rgbt <0.2, 0.3, 1, 0.7> } finish { phong 1 phong_size 20 } }
box { <-2, -0.6, 1>, <2, -0.5, 2> pigment { checker rgbt <1, 1, 1, 0.5> rgb 0.3 scale 0.3 } }
sphere { <0, 1.3, 1>, 0.4
         texture { gradient x texture_map { [0 pigment { rgb <1, 0.5, 0> }] [1 pigment { rgbt <0, 0, 1, 0.9> }] }
                   scale 0.8 translate -0.4*x } }
