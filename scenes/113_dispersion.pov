// Dispersion (interior { dispersion dispersion_samples }): a glass prism splitting a bright
// stripe into bands of the spectrum, a dispersive ball seen partly through it (the split rays
// keep their band), a ball with 3 samples holding a ball of another dispersion, two overlapping
// dispersive lenses, a dispersion with no ior (dropped, as POV-Ray does) and glass.inc's
// I_Glass_Dispersion2 with its fading.
#version 3.7;
#include "glass.inc"
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0, 0.4, -6> look_at <0, 0.1, 0> angle 48 }
light_source { <3, 8, -6> color rgb 1 }
background { rgb <0.02, 0.02, 0.05> }
// the bright stripes behind
plane { z, 3
  pigment { gradient x color_map { [0 rgb 0.05] [0.42 rgb 0.05] [0.43 rgb 1.6] [0.57 rgb 1.6] [0.58 rgb 0.05] [1 rgb 0.05] }
            scale 1.6 translate -0.8 * x }
  finish { ambient 1 diffuse 0 } }
plane { y, -1.2 pigment { checker rgb 0.8 rgb 0.25 } }
// the prism: a vertical triangular bar, an edge towards the camera
prism { linear_sweep linear_spline -1, 1, 4, <-0.8, -0.6>, <0.8, -0.6>, <0, 0.8>, <-0.8, -0.6>
  rotate 180 * y scale <1, 0.8, 1> translate <-0.2, 0.15, 0>
  pigment { rgbf 1 } finish { ambient 0 diffuse 0 specular 0.4 }
  interior { ior 1.5 dispersion 1.25 dispersion_samples 6 } }
// a dispersive ball behind the prism's edge
sphere { <0.5, 0.55, 1.2>, 0.55 pigment { rgbf <1, 1, 1, 0.95> } finish { ambient 0 diffuse 0.05 }
  interior { ior 1.4 dispersion 1.15 } }
// a ball of 3 samples holding one of another dispersion
sphere { <-1.9, -0.35, -0.2>, 0.6 pigment { rgbf 1 } finish { ambient 0 diffuse 0 }
  interior { ior 1.3 dispersion 1.2 dispersion_samples 3 } }
sphere { <-1.9, -0.35, -0.2>, 0.3 pigment { rgbf 1 } finish { ambient 0 diffuse 0 }
  interior { ior 1.6 dispersion 1.05 dispersion_samples 5 } }
// two overlapping lenses
sphere { <1.6, -0.6, -0.6>, 0.45 pigment { rgbf 1 } finish { ambient 0 diffuse 0 }
  interior { ior 1.45 dispersion 1.2 } }
sphere { <2.0, -0.6, -0.5>, 0.4 pigment { rgbf 1 } finish { ambient 0 diffuse 0 }
  interior { ior 1.25 dispersion 1.1 dispersion_samples 4 } }
// dispersion without an ior: the air's index, no dispersion
sphere { <-0.9, -0.85, -1.6>, 0.3 pigment { rgbf <1, 0.8, 0.8, 0.9> } finish { ambient 0.1 diffuse 0.3 }
  interior { dispersion 1.3 } }
// glass.inc's dispersive interior, fading exponentially
sphere { <0.4, -0.85, -1.8>, 0.32 pigment { rgbf <0.9, 1, 0.9, 0.95> } finish { ambient 0 diffuse 0.1 }
  interior { I_Glass_Dispersion2 } }
