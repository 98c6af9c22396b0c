// A declared function with parameters, called with different values by two isosurfaces.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0, 0> angle 50 }
light_source { <-4, 7, -5> color rgb 1 }
plane { y, -1.2 pigment { color rgb 0.75 } }
// a superquadric-like blob: Rx, Ry, Rz semi-axes
#declare Ellipsoid = function(x, y, z, Rx, Ry, Rz) {
  sqrt(x*x/(Rx*Rx) + y*y/(Ry*Ry) + z*z/(Rz*Rz)) - 1
}
isosurface {
  function { Ellipsoid(x, y, z, 1, 0.6, 0.8) }
  contained_by { box { <-1.05, -0.65, -0.85>, <1.05, 0.65, 0.85> } }
  accuracy 0.002
  max_gradient 1.8
  pigment { color rgb <1, 0.5, 0.2> } finish { phong 0.6 }
  translate x * -1.3
}
isosurface {
  function { Ellipsoid(x, y, z, 0.5, 1, 0.5) }
  contained_by { box { <-0.55, -1.05, -0.55>, <0.55, 1.05, 0.55> } }
  accuracy 0.002
  max_gradient 2.2
  pigment { color rgb <0.4, 0.5, 1> } finish { phong 0.6 }
  translate x * 1.3
}
