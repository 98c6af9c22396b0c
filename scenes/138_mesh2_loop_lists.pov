// A mesh2 whose vertex, normal, uv and face lists are written by #while loops (as balcony's
// cloth.inc and shapes.inc's height field macros write them): each long list is read as one
// list of values (sdl/directives/mesh_lists.py), a uv-mapped checker shows the uv vectors.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 1.6, -1.4> look_at <0.5, 0, 0.45> angle 50 }
light_source { <3, 5, -4> color rgb 1 }
background { rgb <0.2, 0.3, 0.4> }
#declare N = 24;
#declare F1 = <0, N, N+1>;
#declare F2 = <0, N+1, 1>;
#macro H(U, V) (0.12 * sin(7 * U) * cos(5 * V)) #end
mesh2 {
  vertex_vectors { N*N,
    #local i = 0; #while (i < N) #local j = 0; #while (j < N)
      <i/(N-1), H(i/(N-1), j/(N-1)), j/(N-1)>,
    #local j = j + 1; #end #local i = i + 1; #end }
  normal_vectors { N*N
    #local i = 0; #while (i < N) #local j = 0; #while (j < N)
      <-0.84 * cos(7*i/(N-1)) * cos(5*j/(N-1)), 1, 0.6 * sin(7*i/(N-1)) * sin(5*j/(N-1))>
    #local j = j + 1; #end #local i = i + 1; #end }
  uv_vectors { N*N,
    #local i = 0; #while (i < N) #local j = 0; #while (j < N)
      #if ((j < N-1) | (i < N-1)) <i/(N-1), j/(N-1)>, #else <i/(N-1), j/(N-1)> #end
    #local j = j + 1; #end #local i = i + 1; #end }
  face_indices { (N-1)*(N-1)*2,
    #local A = 0; #while (A < (N-1)*N) #if (mod(A+1, N)) F1+A, F2+A, #end #local A = A + 1; #end }
  texture { uv_mapping pigment { checker rgb <0.9, 0.5, 0.1> rgb <0.1, 0.3, 0.8> scale 0.125 }
            finish { specular 0.4 } }
}
