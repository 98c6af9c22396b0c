// A camera normal on a panoramic camera: POV-Ray evaluates it at the type's own coordinates of the image
// point (tests/test_camera_normal.py compares it with POV-Ray).
#include "_scene.inc"          // from tests/data/cameras (a library path)
camera { panoramic location <0, 1, -2> look_at <0, 0.5, 2> normal { bumps 0.3 scale 0.2 } }
