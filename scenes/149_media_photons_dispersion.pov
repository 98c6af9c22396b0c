// Photons in media behind a dispersive interior: a tinted glass sphere (the photon target) splits
// each white photon of a spotlight into 5 bands (interior { dispersion }), each refracted alone
// into a box of scattering media, where each deposits its own photons along its path; POV-Ray
// traces the bands one after another, so the random draws of their deposits follow the bands'
// order (the spread beam glows in the media).  POV-Ray tints a split photon's later bands by the
// filter of the last surface refracted through in the bands before (the box's, clear, not the
// tinted glass's): povc traces the photons a second time to do the same (band_filters.py).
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
  interior { media { scattering { 1, 0.15 } samples 4 } }
  photons { refraction on } }
sphere { <-2.1, 0.5, 0>, 0.45
  pigment { rgbf <1, 0.9, 0.7, 0.95> } finish { ambient 0 diffuse 0 }
  interior { ior 1.5 dispersion 1.12 dispersion_samples 5 }
  photons { target refraction on reflection off } }
