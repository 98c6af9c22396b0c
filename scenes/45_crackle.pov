// crackle (one random point per unit cube, the Voronoi diagram of them) with form, metric,
// offset, solid and turbulence; cells (a random value per unit cube).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -5.5> look_at <0, 0.2, 0> angle 60 }
light_source { <4, 8, -6> color rgb 1 }
plane { y, -1 pigment { cells color_map { [0 rgb <0.2, 0.2, 0.3>] [1 rgb <0.9, 0.8, 0.6>] } scale 0.6 } }
sphere { <-2.1, 0, 0>, 0.9
  pigment { crackle color_map { [0 rgb 0] [0.08 rgb <0.1, 0.2, 0.5>] [1 rgb 1] } scale 0.35 } }
sphere { <0, 0, 0>, 0.9
  pigment { crackle solid color_map { [0 rgb <0.8, 0.2, 0.1>] [0.5 rgb <0.9, 0.9, 0.3>] [1 rgb <0.1, 0.4, 0.8>] }
            scale 0.3 } }
sphere { <2.1, 0, 0>, 0.9
  pigment { crackle form <1, 0, 0> metric 1 offset 0.1 scale 0.5 } }
sphere { <-1.05, 0.2, -1.8>, 0.55
  pigment { crackle metric 3 form <0.8, 0.4, -0.3> turbulence 0.3 scale 0.25 } }
sphere { <1.05, 0.2, -1.8>, 0.55
  pigment { crackle offset 0.3 form <-2, 1.5, 0.5> color_map { [0 rgb <0.1, 0.5, 0.1>] [1 rgb <1, 1, 0.8>] }
            scale 0.2 rotate <20, 30, 0> } }
