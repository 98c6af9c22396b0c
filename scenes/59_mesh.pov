// Meshes: mesh2 of a smooth-shaded sphere built by loops, a mesh of flat and smooth triangles
// with textures of their own, the same declared mesh placed three times, a mesh with an
// inside_vector cut by CSG, and lone triangle and smooth_triangle objects.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.2, -7> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 9, -6> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.4 }
plane { y, -1 pigment { checker color rgb 0.85 color rgb 0.55 scale 0.8 } }

// a sphere of 12 x 24 quads, its normals the radius (smooth), its vertices on the sphere
#declare Rings = 12;
#declare Segments = 24;
#declare Ball = mesh2 {
  vertex_vectors {
    (Rings + 1) * Segments,
    #for (I, 0, Rings)
      #for (J, 0, Segments - 1)
        <sin(pi * I / Rings) * cos(2 * pi * J / Segments), cos(pi * I / Rings),
         sin(pi * I / Rings) * sin(2 * pi * J / Segments)>,
      #end
    #end
  }
  normal_vectors {
    (Rings + 1) * Segments,
    #for (I, 0, Rings)
      #for (J, 0, Segments - 1)
        <sin(pi * I / Rings) * cos(2 * pi * J / Segments), cos(pi * I / Rings),
         sin(pi * I / Rings) * sin(2 * pi * J / Segments)>,
      #end
    #end
  }
  face_indices {
    Rings * Segments * 2,
    #for (I, 0, Rings - 1)
      #for (J, 0, Segments - 1)
        #declare A = I * Segments + J;
        #declare B = I * Segments + mod(J + 1, Segments);
        <A, B, B + Segments>, <A, B + Segments, A + Segments>,
      #end
    #end
  }
  inside_vector y
}
object { Ball translate <-2.2, 0, 0.5> pigment { color rgb <0.9, 0.5, 0.2> } finish { phong 0.6 } }

// flat and smooth triangles, each with a texture of its own or the mesh's
#declare Red = texture { pigment { color rgb <0.9, 0.15, 0.1> } }
#declare Blue = texture { pigment { color rgb <0.2, 0.3, 0.9> } finish { specular 0.5 } }
#declare Tent = mesh {
  triangle { <-1, 0, -1>, <1, 0, -1>, <0, 1.6, 0> texture { Red } }
  triangle { <1, 0, -1>, <1, 0, 1>, <0, 1.6, 0> texture { Blue } }
  smooth_triangle { <1, 0, 1>, <1, 0.5, 1>, <-1, 0, 1>, <-1, 0.5, 1>, <0, 1.6, 0>, <0, 1, 1> }
  smooth_triangle { <-1, 0, 1>, <-1, 0.3, 0>, <-1, 0, -1>, <-1, 0.3, -0.5>, <0, 1.6, 0>, <-0.5, 1, 0> texture { Red } }
  pigment { color rgb <0.3, 0.8, 0.3> }
}
object { Tent scale 0.6 translate <0.2, -1, -1.6> }
object { Tent scale 0.6 rotate y * 40 translate <1.6, -1, -0.9> }
object { Tent scale <0.5, 0.9, 0.5> rotate y * -25 translate <-0.7, -1, -2.4> }

// a closed mesh (a box of 12 triangles) with an inside vector, cut by a sphere
difference {
  mesh {
    triangle { <-1, -1, -1>, <1, -1, -1>, <1, 1, -1> }  triangle { <-1, -1, -1>, <1, 1, -1>, <-1, 1, -1> }
    triangle { <-1, -1, 1>, <1, 1, 1>, <1, -1, 1> }    triangle { <-1, -1, 1>, <-1, 1, 1>, <1, 1, 1> }
    triangle { <-1, -1, -1>, <-1, 1, 1>, <-1, -1, 1> }  triangle { <-1, -1, -1>, <-1, 1, -1>, <-1, 1, 1> }
    triangle { <1, -1, -1>, <1, -1, 1>, <1, 1, 1> }    triangle { <1, -1, -1>, <1, 1, 1>, <1, 1, -1> }
    triangle { <-1, -1, -1>, <-1, -1, 1>, <1, -1, 1> }  triangle { <-1, -1, -1>, <1, -1, 1>, <1, -1, -1> }
    triangle { <-1, 1, -1>, <1, 1, 1>, <-1, 1, 1> }    triangle { <-1, 1, -1>, <1, 1, -1>, <1, 1, 1> }
    inside_vector <0.3, 1, 0.1>
  }
  sphere { <0.6, 0.6, -0.6>, 0.9 }
  pigment { color rgb <0.95, 0.9, 0.4> }
  scale 0.8 rotate y * 30 translate <2.4, -0.2, 1.4>
}

triangle { <-3.6, -1, -2.5>, <-2.4, -1, -2.8>, <-3.0, 0.4, -2.2> pigment { color rgb <0.6, 0.2, 0.8> } }
smooth_triangle { <-1.4, 1.6, 2>, <-0.5, 0, -1>, <0.6, 1.8, 2.2>, <0.5, 0.2, -1>, <-0.3, 2.8, 2.4>, <0, 0.6, -1>
  pigment { color rgb <0.2, 0.8, 0.8> } finish { phong 0.8 phong_size 20 } }
