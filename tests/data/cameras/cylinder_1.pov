// The cylinder 1 camera (tests/test_cameras.py compares it with POV-Ray).
#include "_scene.inc"
camera { cylinder 1 location <0, 1, -2> look_at <0, 0.5, 2> angle 150 }
