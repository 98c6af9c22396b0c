// STRESS: rays exactly along box edges, exactly in box faces, and direction
// components exactly zero. Render at an odd size (81x61): the centre
// column's rays then have d.x == 0 exactly and the centre row's d.y == 0,
// and the camera (at x = 0, y = 0) lies in the planes x = 0 and y = 0 of
// the box { <0,0,-1>, <1,1,1> }: those rays run inside its left and bottom
// faces, and the centre ray runs exactly along its edge x = y = 0. A second
// box's corner <-1.5,-1,3> .. lies on no axis but its edges are axis-aligned
// with the camera's zero components too.
// EXPECT: the box's left and bottom outlines are straight (the centre
// column and row are either all box or all background, never a mix), no
// NaN, the same image every time.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -5> look_at <0, 0, 0> angle 50 }
light_source { <-3, 5, -6> color rgb 1 }
background { color rgb <0.1, 0.1, 0.2> }
box { <0, 0, -1>, <1, 1, 1> pigment { color rgb <1, 0.6, 0.2> } }
box { <-1.5, -1, 3>, <0, 0, 4> pigment { color rgb <0.3, 0.6, 1> } }
