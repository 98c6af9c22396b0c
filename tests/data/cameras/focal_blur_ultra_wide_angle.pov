// Focal blur on an ultra_wide_angle camera (its rays sqrt(1 + sin^2 x sin^2 y) long before the blur).
#include "_scene.inc"
camera { ultra_wide_angle angle 160 location <0, 1, -6> look_at <0, 0.5, 2> aperture 0.8 blur_samples 19 focal_point <0, 0, 3> }
