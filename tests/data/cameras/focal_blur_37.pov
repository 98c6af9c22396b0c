// Focal blur on the 37-point grid, stopping early where the samples agree (confidence, variance).
#include "_scene.inc"
camera { location <0, 1, -6> look_at <0, 0.5, 2> angle 60 aperture 0.8 blur_samples 10, 37
         focal_point <-3, 0, 1> confidence 0.95 variance 1/200 }
