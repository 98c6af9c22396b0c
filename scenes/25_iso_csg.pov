// An isosurface inside CSG: a sphere by function with a box bitten out of it, and a cylinder through it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -5> look_at <0, 0, 0> angle 45 }
light_source { <-4, 7, -5> color rgb 1 }
plane { y, -1.2 pigment { color rgb 0.75 } }
difference {
  isosurface {
    function { sqrt(x*x + y*y + z*z) - 1 }
    contained_by { box { -1.1, 1.1 } }
    accuracy 0.002
    max_gradient 1.1
    all_intersections
  }
  box { <0, 0, -2>, <2, 2, 0> }
  cylinder { <-2, 0, 0>, <2, 0, 0>, 0.35 }
  pigment { color rgb <0.9, 0.35, 0.3> } finish { phong 0.6 }
  rotate y * -30
}
