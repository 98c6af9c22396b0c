// Photon mapping: a tinted glass sphere focuses a refractive caustic on the floor, a mirror
// cylinder throws a reflective one (photons shot at each target, gathered on the floor).
#version 3.7;
global_settings { assumed_gamma 1.0 photons { spacing 0.02 radius 0.2 } }
camera { location <0, 3.2, -5> look_at <0, 0.4, 0> angle 42 }
light_source { <3, 7, -2> color rgb 1.2 }
plane { y, 0 pigment { color rgb <0.9, 0.85, 0.8> } finish { diffuse 0.8 ambient 0.05 } }
sphere { <-0.6, 0.8, 0>, 0.8
  pigment { color rgbf <1, 0.8, 0.5, 0.9> }
  finish { ambient 0 diffuse 0 phong 0.8 }
  interior { ior 1.45 }
  photons { target refraction on reflection off }
}
cylinder { <1.2, 0, 0.6>, <1.2, 1.2, 0.6>, 0.35
  pigment { color rgb <0.8, 0.85, 0.9> }
  finish { ambient 0 diffuse 0.1 reflection 0.8 }
  photons { target reflection on }
}
