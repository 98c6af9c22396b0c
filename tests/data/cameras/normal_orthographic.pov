// A camera normal on an orthographic camera (a slope pattern: its value's slope tilts the rays).
#include "_scene.inc"
camera { orthographic location <0, 1, -6> look_at <0, 0.5, 2> normal { gradient x 0.4 scale 0.05 } }
