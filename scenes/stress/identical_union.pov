// STRESS: identical spheres with different pigments in a union (perfect
// z-fighting): sphere { 0, 1 } red and the same sphere green; on the right
// the same with the green one declared first.
// EXPECT: each union shows ONE colour over its whole surface (which one is
// the renderer's choice, but it must not mix): no pixel of the other
// colour, no speckles, the same every render.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -6> look_at <0, 0, 0> angle 50 }
light_source { <3, 5, -6> color rgb 1 }
background { color rgb <0.1, 0.1, 0.2> }
union { sphere { 0, 1 pigment { color rgb <1, 0, 0> } }
        sphere { 0, 1 pigment { color rgb <0, 1, 0> } } translate -1.2*x }
union { sphere { 0, 1 pigment { color rgb <0, 1, 0> } }
        sphere { 0, 1 pigment { color rgb <1, 0, 0> } } translate 1.2*x }
