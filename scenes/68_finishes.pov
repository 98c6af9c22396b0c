// Finishes beyond the plain terms: variable reflection (min, max, falloff), Fresnel
// reflection of glass and water, metallic reflection tinted by the pigment, a reflection
// exponent, conserve_energy, thin-film iridescence (with turbulence) and albedo.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 irid_wavelength <0.25, 0.18, 0.14> }
camera { location <0, 3, -8> look_at <0, 0.7, 0> angle 52 }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.4 }
sky_sphere { pigment { gradient y color_map { [0 color rgb <0.9, 0.85, 0.7>] [1 color rgb <0.2, 0.35, 0.8>] } } }

plane { y, 0
  pigment { checker color rgb <0.8, 0.25, 0.1> color rgb 0.9 }
  finish { reflection { 0.05, 0.6 falloff 2 } diffuse 0.7 } }
// metallic gold: highlights and reflection tinted by the pigment
sphere { <-2.4, 1, 0>, 1 pigment { color rgb <0.9, 0.7, 0.2> }
  finish { reflection { 0.8 metallic } diffuse 0.2 specular 0.6 roughness 0.02 metallic } }
// glass: Fresnel reflection, and the light that is not reflected passes
sphere { <0, 1, 0>, 1 pigment { color rgbf <0.9, 0.95, 1, 0.9> }
  finish { reflection { 1 fresnel } conserve_energy specular 0.4 } interior { ior 1.5 } }
// a soap film
sphere { <2.4, 1, 0>, 1 pigment { color rgb <0.3, 0.4, 0.9> }
  finish { irid { 0.35 thickness 0.5 turbulence 0.3 } phong 0.5 diffuse albedo 0.6 } }
// water-like Fresnel between two colours, specular albedo
sphere { <1.2, 0.45, -2>, 0.45 pigment { color rgb <0.2, 0.8, 0.3> }
  finish { reflection { 0.1, 0.7 fresnel } specular albedo 0.3 roughness 0.02 } interior { ior 1.33 } }
// a reflection exponent, and the old reflection_exponent keyword
sphere { <-1.2, 0.45, -2>, 0.45 pigment { color rgb 0.3 } finish { reflection { 0.7 exponent 2 } } }
box { <-0.35, 0, -3.2>, <0.35, 0.7, -2.5> pigment { color rgb <0.8, 0.3, 0.6> }
  finish { reflection 0.5 reflection_exponent 0.5 phong albedo 0.4 phong_size 20 } }
