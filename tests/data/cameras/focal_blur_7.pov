// Focal blur on POV-Ray's 7-point hexagonal grid (tests/test_cameras.py compares it with POV-Ray).
#include "_scene.inc"
camera { location <0, 1, -6> look_at <0, 0.5, 2> angle 60 aperture 0.6 blur_samples 7 focal_point <0, 0, 3> }
