// Photons in a scene with media: a glass sphere's caustic falls on a floor inside a hollow box
// of absorbing, faintly emitting media (which lets photons through: refraction on), so the
// photons are dimmed (and brightened by the emission) on their way through it, as POV-Ray's
// photon rays are; a second sphere's photons cross a pass_through slab of media first; a box of scattering media
// beside it is crossed by a second sphere's shadow, which stays dark in the media: their light
// samples heed photons (a refracting target shadows fully), unlike the box above it with
// collect off, where the light comes through the sphere filtered.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 photons { spacing 0.02 radius 0.2 } }
camera { location <0, 3.4, -5.5> look_at <0, 0.4, 0> angle 46 }
light_source { <3, 6, 1.5> color rgb 1.3 }
plane { y, 0 pigment { color rgb <0.9, 0.85, 0.8> } finish { diffuse 0.8 ambient 0.05 } }

sphere { <-1.2, 1.0, 0>, 0.6
  pigment { color rgbf <1, 0.9, 0.6, 0.9> } finish { ambient 0 diffuse 0 phong 0.6 }
  interior { ior 1.5 } photons { target refraction on reflection off } }
box { <-2.6, -0.1, -1.2>, <-0.3, 0.3, 1.0>
  pigment { rgbt 1 } hollow
  interior { media { absorption <0.2, 0.9, 1.4> emission <0.05, 0.02, 0> } }
  photons { refraction on collect off } }

sphere { <1.3, 1.9, 0.4>, 0.35
  pigment { color rgbf <1, 1, 1, 0.95> } finish { ambient 0 diffuse 0 }
  interior { ior 1.3 } photons { target refraction on reflection off } }
// a pass-through slab of absorbing media between the light and that sphere: its photons cross it
box { <0.6, 2.7, -0.6>, <2.8, 3.0, 1.6>
  pigment { rgbt 1 } hollow
  interior { media { absorption <1.5, 0.4, 0.1> } }
  photons { pass_through } }
box { <0.3, 0.01, -0.5>, <1.6, 0.75, 1.4>
  pigment { rgbt 1 } hollow
  interior { media { scattering { 1, 0.4 } } } }
box { <0.3, 0.8, -0.5>, <1.6, 1.45, 1.4>
  pigment { rgbt 1 } hollow
  interior { media { scattering { 1, 0.4 } collect off } } }
