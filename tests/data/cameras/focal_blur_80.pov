// Focal blur beyond the grids: samples 38 to 80 spread over the aperture by a Halton sequence.
#include "_scene.inc"
camera { location <0, 1, -6> look_at <0, 0.5, 2> angle 60 aperture 0.5 blur_samples 80 focal_point <3, 0.5, 0> }
