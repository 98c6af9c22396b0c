// Photons in media whose density varies: a glass sphere (the photon target) focuses a
// spotlight's photons into a box of scattering media thickening along its length (a gradient).
// A photon leg in them is dimmed by the extinction at its deposits (the mean over each interval,
// POV-Ray's optical depth), which the random draws place in POV-Ray's depth-first order: povc
// traces the photons twice, to lay the draws out first.
// povc: warn-pct=99.5 reason="the surface and media photons are POV-Ray's, colours included (tests/test_photon_lights.py); the varying media's own render differs: without media photons the scene is 99.52% at 80x60 (with them 99.73%, 99.77% at 160x120)"
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6
  photons { spacing 0.02 media 40 radius 0.1, 1, 0.1, 1 } }
camera { location <0, 5.5, -3.5> look_at <0, 0, 0.2> angle 50 }
light_source { <0, 6, -2.5> color rgb 0.25 photons { refraction off reflection off } media_interaction off }
light_source { <-9, 0.5, 0> color rgb <1.2, 1.1, 1.4>
  spotlight radius 3 falloff 4 point_at <0, 0.5, 0>
  photons { refraction on reflection off } }
plane { y, -0.01 pigment { checker rgb 0.6 rgb 0.3 } }
box { <-1.4, -0.005, -1.2>, <2.5, 1.2, 1.2> hollow
  pigment { rgbf 1 }
  interior { media { scattering { 1, 0.3 } samples 4
    density { gradient x scale 4 translate -1.4*x color_map { [0 rgb 0.3] [1 rgb 1.7] } } } }
  photons { refraction on } }
sphere { <-2.1, 0.5, 0>, 0.45
  pigment { rgbf 1 } finish { ambient 0 diffuse 0 }
  interior { ior 1.5 }
  photons { target refraction on reflection off } }
