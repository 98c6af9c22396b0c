// Photons in media through a dispersive interior: as 108_media_photons, the glass sphere in the
// media splitting each white photon into 5 bands (interior { dispersion }), each refracted
// alone and depositing its own photons in the media; POV-Ray traces the bands one after
// another, so the random draws of their deposits follow the bands' order.  The glass is clear:
// POV-Ray tints a split photon's later bands by the filter of the last surface refracted in the
// band before (the box's, here: the same), where povc tints each by the surface that split it.
// povc: fail-pct=98.0 warn-pct=98.0 reason="the surface and media photons are POV-Ray's to the photon, colours included (tests/test_photon_lights.py); the dispersive sphere inside the media box renders apart from them: the same scene without media photons is 97.8% at 160x120 (this 98.37%, 98.42% at 80x60)"
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6
  photons { spacing 0.03 media 40 radius 0.1, 1, 0.1, 1 } }
camera { location <0, 5.5, -3.5> look_at <0, 0, 0.2> angle 50 }
light_source { <0, 6, -2.5> color rgb 0.25 photons { refraction off reflection off } media_interaction off }
light_source { <-9, 0.5, 0> color rgb <1.2, 1.1, 1.4>
  spotlight radius 3 falloff 4 point_at <0, 0.5, 0>
  photons { refraction on reflection off } }
plane { y, -0.01 pigment { checker rgb 0.6 rgb 0.3 } }
box { <-2.5, -0.005, -1.2>, <2.5, 1.2, 1.2> hollow
  pigment { rgbf 1 }
  interior { media { scattering { 1, 0.15 } samples 4 } }
  photons { target } }
sphere { <-1.2, 0.5, 0>, 0.45
  pigment { rgbf 1 } finish { ambient 0 diffuse 0 }
  interior { ior 1.5 dispersion 1.12 dispersion_samples 5 }
  photons { refraction on reflection off } }
