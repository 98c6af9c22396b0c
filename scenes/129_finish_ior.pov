// The finish's old interior keywords (ior, caustics, refraction): POV-Ray 3.7 warns and moves them
// to the object's interior where its texture is plain or layered (the top layer's finish), the ior
// over the interior's own, the caustics as written; refraction dims the light through the surface.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.7, 0> angle 56 }
light_source { <-4, 9, -5> color rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.3 } }
plane { z, 3 pigment { checker rgb <0.9, 0.5, 0.2> rgb 0.2 scale 0.5 } }
#declare Glass = finish { ior 1.5 phong 0.5 }
sphere { <-2.2, 0.7, 0>, 0.7 pigment { rgbf <0.9, 1, 0.9, 0.9> } finish { Glass } }
sphere { <-0.7, 0.7, 0>, 0.7 pigment { rgbf <0.9, 1, 0.9, 0.9> } finish { ior 1.33 refraction 0.6 } }
sphere { <0.8, 0.7, 0>, 0.7 pigment { rgbf <1, 0.9, 0.9, 0.9> } finish { ior 1.2 caustics 0.8 } interior { ior 2.0 } }
// layered: the top layer's finish counts, not the one below
sphere { <2.3, 0.7, 0>, 0.7
  texture { pigment { rgbf <0.9, 0.9, 1, 0.9> } finish { ior 2.0 } }
  texture { pigment { gradient y color_map { [0.5 rgbt 1] [0.5 rgbf <1, 1, 0.6, 0.8>] } scale 0.3 } finish { ior 1.4 } } }
// a union's texture handed to its members, the finish's ior with it
union { sphere { <0, 0.45, 0>, 0.45 } cylinder { <0, 0, 0>, <0, 1.2, 0>, 0.2 }
  pigment { rgbf <0.9, 1, 1, 0.85> } finish { ior 1.6 refraction 0.8 } translate <0.9, 0, -1.8> }
// an interior's refraction: replaced by a plain texture's finish (1), kept under a texture_map
sphere { <-2.2, 0.45, -1.9>, 0.45 pigment { rgbf <1, 1, 0.8, 0.9> } interior { ior 1.3 refraction 0.3 } }
sphere { <-1.1, 0.45, -1.9>, 0.45
  texture { gradient y texture_map { [0 pigment { rgbf <1, 1, 0.8, 0.9> }] [1 pigment { rgbf <0.8, 1, 1, 0.9> }] } }
  interior { ior 1.3 refraction 0.3 } }
