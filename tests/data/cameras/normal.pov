// A camera normal: the rays tilted by a pattern evaluated at the image point (u, v, 0).
#include "_scene.inc"
camera { location <0, 1, -6> look_at <0, 0.5, 2> angle 60 normal { bumps 0.3 scale 0.1 } }
