// Animation: what the frame's clock values move.  A sphere orbits with the clock, a box
// turns by clock_delta per frame_number, the sky's colour follows the clock, and the
// frame counters choose objects (#if) and scale the floor's checker.  Rendered as a still
// it is frame 0 at clock 0; tests/test_animation.py renders it as 10 frames (+KFF10)
// and compares each with POV-Ray's.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.5, 0> angle 50 }
light_source { <-4, 8, -6> color rgb 1 }
background { color rgb <0.2 + 0.5 * clock, 0.3, 0.6 - 0.4 * clock> }
plane { y, -1 pigment { checker color rgb 0.85 color rgb 0.45 scale 1 + 0.05 * final_frame } }

#declare Angle = 360 * clock;
sphere { <2, 0, 0>, 0.6 rotate y * Angle pigment { color rgb <0.9, 0.4, 0.2> }
  finish { phong 0.5 } }
box { -0.7, 0.7 rotate y * 36 * clock_delta * frame_number
  pigment { color rgb <0.3, 0.6 + 0.3 * clock_on, 0.9> } }
#if (frame_number > (initial_frame + final_frame) / 2)
  cylinder { <-2.5, -1, 1.5>, <-2.5, 1.2, 1.5>, 0.3 pigment { color rgb <0.4, 0.9, 0.4> } }
#else
  cone { <-2.5, -1, 1.5>, 0.5, <-2.5, 1.2, 1.5>, 0 pigment { color rgb <0.9, 0.9, 0.3> } }
#end
#declare Bob = function { 0.4 * sin(2 * pi * clock) }
sphere { <0, 1.4 + Bob(0, 0, 0), 0>, 0.3 pigment { color rgb <0.8, 0.3, 0.8> } }
