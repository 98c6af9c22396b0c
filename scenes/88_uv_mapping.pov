// uv_mapping: patterns at the surface's own <u, v, 0> (tracer/uv_mapping.py, tracer/uv_coords.py).
// A sphere with an image_map and one with a gradient, a box's cube map, a torus, a mesh2 and a
// mesh with uv_vectors (a uv-mapped normal on one), an object's uv_mapping flag on a rotated
// sphere, a plane and a lone triangle taking the world x and y, and a filtering uv checker
// casting its pattern into the shadow.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4.5, -7.5> look_at <0, 0.6, 0.3> angle 55 }
light_source { <-6, 12, -9> color rgb 1 }
light_source { <6, 6, -6> color rgb 0.3 shadowless }
background { color rgb <0.3, 0.4, 0.6> }
plane { y, 0 pigment { uv_mapping checker color rgb 0.85 color rgb 0.55 scale 0.75 } }

// the sphere's uv: the image once around it
sphere { <-3, 1, 0>, 0.9
  pigment { uv_mapping image_map { png "test.png" interpolate 2 } }
  finish { specular 0.3 }
  rotate y * 25 translate <0, 0, 0.5>
}
// the object's flag: its later transforms leave the map on the sphere
sphere { 0, 0.7
  uv_mapping
  pigment { gradient x color_map { [0 color rgb <1, 0.3, 0.1>] [0.5 color rgb 1] [1 color rgb <0.1, 0.2, 0.9>] }
            frequency 4 }
  scale <1, 1.3, 1> rotate <30, 0, 40> translate <-1.2, 1, -1.2>
}
// the box's cube map
box { -0.7, 0.7
  texture { uv_mapping pigment { checker color rgb <0.1, 0.4, 1> color rgb 1 scale <1/12, 1/9, 1> } }
  rotate <15, 35, 0> translate <0.6, 0.8, 0.4>
}
// the torus: u around y, v around the tube
torus { 0.6, 0.25
  pigment { uv_mapping checker color rgb <0.2, 0.9, 0.3> color rgb 0.1 scale <1/16, 1/6, 1> }
  rotate x * -50 translate <2.6, 0.9, -0.6>
}
// a mesh2 with uv_vectors, and a bumpy uv-mapped normal
mesh2 {
  vertex_vectors { 4, <-0.8, 0, 0>, <0.8, 0, 0>, <0.8, 1.6, 0>, <-0.8, 1.6, 0> }
  uv_vectors { 4, <0, 0>, <1, 0>, <1, 1>, <0, 1> }
  face_indices { 2, <0, 1, 2>, <0, 2, 3> }
  uv_mapping
  texture { pigment { radial frequency 8 color_map { [0.5 color rgb <1, 0.8, 0.2>] [0.5 color rgb <0.6, 0.1, 0.4>] }
                      rotate x * 90 translate <0.5, 0.5, 0> }
            normal { bumps 0.6 scale 0.08 } }
  rotate y * -25 translate <1.9, 0, 2.6>
}
// a mesh of triangles with uv_vectors
mesh {
  triangle { <0, 0, 0>, <1.2, 0, 0>, <0, 1.2, 0> uv_vectors <0, 0>, <1, 0>, <0, 1> }
  triangle { <1.2, 0, 0>, <1.2, 1.2, 0>, <0, 1.2, 0> uv_vectors <1, 0>, <1, 1>, <0, 1> }
  pigment { uv_mapping checker color rgbf <1, 0.2, 0.2, 0.8> color rgb <0.2, 0.2, 0.2> scale 0.25 }
  rotate <0, 20, 0> translate <-1.4, 0.3, 2.4>
}
// a lone triangle: the world x and y
triangle { <-0.6, 0, -2.4>, <0.6, 0, -2.4>, <0, 1.2, -2.6>
  pigment { uv_mapping checker color rgb <0.9, 0.9, 0.2> color rgb <0.3, 0.1, 0.6> scale 0.2 }
}
