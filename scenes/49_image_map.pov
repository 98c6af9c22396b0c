// image_map: POV-Ray's test picture wrapped four ways (planar, spherical, cylindrical, torus),
// without interpolation and with bilinear, normalised-distance and bicubic blending, once,
// a file gamma, and a palette image with its transparency and transmit all.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"

camera { location <0, 3.2, -9> look_at <0, 0.6, 0> angle 50 }
light_source { <-10, 20, -20> color White }
background { color rgb <0.2, 0.25, 0.3> }
plane { y, -1 pigment { checker color rgb 0.8 color rgb 0.4 } }

// planar, once, bilinear: the picture on a box face, clear (the box's own colour) around it
box { <-1, -1, -0.01>, <1, 1, 0.01>
  pigment { image_map { png "test.png" once interpolate 2 } translate <-0.5, -0.5, 0> scale <3, 2, 1> }
  finish { ambient 0.3 }
  rotate -10*y translate <-2.8, 0.6, 1.5> }

// spherical, normalised distance, a file gamma given
sphere { 0, 1
  pigment { image_map { png "test.png" gamma 2.2 map_type 1 interpolate 4 } }
  rotate <0, -60, 20> translate <0, 0.1, 0> }

// cylindrical, bicubic
cylinder { <0, 0, 0>, <0, 1, 0>, 0.8
  pigment { image_map { png "plasma2.png" map_type 2 interpolate 3 } }
  scale <1, 2, 1> translate <2.6, -1, 0.5> }

// torus map on a torus of major radius 1
torus { 1, 0.35
  pigment { image_map { png "test.png" map_type 5 } }
  rotate -30*x translate <0.3, -0.6, -2.3> }

// a palette image with transparency, made more transparent still
box { <0, 0, 0>, <1, 1, 0.01>
  pigment { image_map { png "fract003.png" transmit all 0.3 } }
  translate <-0.5, -0.5, 0> scale 1.6 translate <-1.2, 0.2, -2.5> }
