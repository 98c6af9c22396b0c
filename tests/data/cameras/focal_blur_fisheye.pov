// Focal blur on a fisheye camera (its rays unit long before the blur), pixels outside the circle black.
#include "_scene.inc"
camera { fisheye location <0, 1, -6> look_at <0, 0.5, 2> angle 150 aperture 1 blur_samples 19 focal_point <0, 0, 3> }
