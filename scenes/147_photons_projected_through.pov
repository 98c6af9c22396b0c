// Photons from a light projected_through an object: POV-Ray shoots only the photons that meet
// the object, each from where it leaves it (the distance to there counting as travelled), so a
// small ball near the light passes part of the glass sphere's caustic; the light itself shines
// only through the ball too, a round spot on the glass and the floor.
// povc: warn-pct=99.5 reason="the photons are POV-Ray's (tests/test_photon_lights.py), to the bit but for 382 of the 2206 on the floor, whose heights differ in the last bit (0 or +-2.8e-17): that reorders near photons in POV-Ray's kd-tree, and so a few gathers at the caustic's edge (povc loading POV-Ray's own map: 100%; 99.94% at 80x60, 99.92% at 160x120)"
#version 3.7;
global_settings { assumed_gamma 1.0 photons { spacing 0.02 } }
camera { location <0, 5, -7> look_at <0, 0.4, 0> angle 40 }
light_source { <4, 8, 3> color rgb 1
  projected_through { sphere { <2.8, 5.9, 2.1>, 0.16 } } }
light_source { <-3, 5, -6> color rgb 0.25 shadowless photons { refraction off reflection off } }
plane { y, 0 pigment { color rgb <0.9, 0.85, 0.8> } finish { diffuse 0.8 ambient 0.1 } }
sphere { <0, 1, 0>, 1
  pigment { color rgbf <1, 0.95, 0.8, 0.95> }
  finish { ambient 0 diffuse 0 phong 0.8 }
  interior { ior 1.5 }
  photons { target refraction on reflection off } }
