// Focal blur on a spherical camera (its rays turns of the direction).
#include "_scene.inc"
camera { spherical location <0, 1, -6> look_at <0, 0.5, 2> angle 160, 100 aperture 0.7 blur_samples 7 focal_point <0, 0, 3> }
