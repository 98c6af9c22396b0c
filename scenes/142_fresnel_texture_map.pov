// Fresnel reflection on the layers of a texture map: POV-Ray reads the object's interior (ior 1.5)
// for each entry's reflection { fresnel }, as the distribution's subsurface.pov plane needs.
// One entry has a fine normal (a numpy-path texture), the other none.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -4> look_at <0, 0, 0> angle 50 }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.6, 0.7, 1>] [0.7 rgb <0, 0.1, 0.8>] } } }
light_source { <-30, 30, -30> rgb 1 }
plane { y, 0
  texture { checker
    texture { pigment { rgb 0.8 } normal { bumps 0.01 scale 0.001 } finish { reflection { 0.2 fresnel } conserve_energy } }
    texture { pigment { rgb 0.1 } finish { reflection { 0.3 fresnel } conserve_energy } } }
  interior { ior 1.5 } }
sphere { <0, 0.5, 0>, 0.5 pigment { rgb <1, 0.3, 0.2> } }
