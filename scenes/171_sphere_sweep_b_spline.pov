// sphere_sweep with b_spline: a uniform cubic B-spline through six spheres (three segments; the
// curve runs near, not through, the middle spheres), its radius swelling and thinning, and a
// second one arched and turned.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.4, 0> angle 50 }
light_source { <-5, 9, -6> color rgb 1 }
light_source { <6, 4, -4> color rgb 0.35 }
plane { y, -1 pigment { checker color rgb 0.85 color rgb 0.55 } }

sphere_sweep { b_spline 6,
  <-3.5, 0, 0>, 0.2, <-2.5, 1.5, 0>, 0.3, <-1.5, -0.5, 0>, 0.5, <-0.5, 1.5, 0.5>, 0.25,
  <0.5, -0.3, 0>, 0.35, <1.5, 1.0, 0>, 0.2
  pigment { color rgb <0.3, 0.75, 0.4> } finish { specular 0.6 roughness 0.02 } }

sphere_sweep { b_spline 5,
  <2.2, -1.2, 0>, 0.15, <2.2, 0.8, 0>, 0.3, <3.0, 1.2, -0.3>, 0.35, <3.4, -0.4, 0>, 0.25, <3.6, -1.2, 0>, 0.2
  pigment { color rgb <0.9, 0.3, 0.3> } finish { phong 0.5 }
  rotate <0, 30, 0> translate <-0.4, 0.3, 0.5> }
