// sphere_sweep with linear_spline: spheres joined by tapered cylinders (a zig-zag whose radius
// shrinks to 0 at its end, casting shadows on the floor), a tolerance given, and a sweep scaled
// unevenly and rotated with a checker pigment (the texture moves with it).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.5, 0> angle 52 }
light_source { <-5, 9, -6> color rgb 1 }
light_source { <6, 4, -4> color rgb 0.35 }
plane { y, -1 pigment { checker color rgb 0.85 color rgb 0.55 } }

sphere_sweep { linear_spline 5,
  <-3.2, -0.4, 0>, 0.45, <-2.2, 1.2, 0.3>, 0.35, <-1.2, -0.2, -0.2>, 0.3, <-0.2, 1.4, 0.4>, 0.15,
  <0.4, 0.2, -0.6>, 0
  tolerance 1e-4
  pigment { color rgb <0.9, 0.55, 0.25> } finish { phong 0.6 phong_size 30 } }

sphere_sweep { linear_spline 3, <0, 0, 0>, 0.5, <1.6, 0, 0>, 0.25, <1.6, 1.5, 0>, 0.4
  pigment { checker color rgb <0.2, 0.5, 0.9> color rgb 0.95 scale 0.3 }
  scale <1, 0.8, 1.4> rotate <20, -30, 10> translate <1.2, -0.2, 0.5> }
