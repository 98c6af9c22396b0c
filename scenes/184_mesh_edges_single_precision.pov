// A mesh's triangles are tested only where the ray passes the box POV-Ray's tree keeps for each, in
// single precision (mesh.cpp, bbox.cpp).  Seen straight down through fans of eight triangles whose
// shared vertex and edges lie on pixel centres, at coordinates a float does not hold (z = 0.025),
// the rays along the edges on that row pass outside both neighbours' boxes (one box's corner rounds
// past the ray, the other's far side short of it) and show the ground: a dark line through each
// fan, plain (right in the picture) and cut by a box in an intersection (left).  Along x = -0.975
// and 1.025 the floats round the other way and the rays hit.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 5, 0> look_at <0, 0, 0> right x * 4 up z * 3 }
light_source { <-3, 8, -2> color rgb 1 }
background { rgb <0.15, 0.2, 0.3> }
plane { y, -1 pigment { rgb <0.3, 0.5, 0.3> } }
mesh {
  triangle { <-0.975, 0, 0.025>, <-0.075000, 0, 0.025000>, <-0.338604, 0, 0.661396> }
  triangle { <-0.975, 0, 0.025>, <-0.338604, 0, 0.661396>, <-0.975000, 0, 0.925000> }
  triangle { <-0.975, 0, 0.025>, <-0.975000, 0, 0.925000>, <-1.611396, 0, 0.661396> }
  triangle { <-0.975, 0, 0.025>, <-1.611396, 0, 0.661396>, <-1.875000, 0, 0.025000> }
  triangle { <-0.975, 0, 0.025>, <-1.875000, 0, 0.025000>, <-1.611396, 0, -0.611396> }
  triangle { <-0.975, 0, 0.025>, <-1.611396, 0, -0.611396>, <-0.975000, 0, -0.875000> }
  triangle { <-0.975, 0, 0.025>, <-0.975000, 0, -0.875000>, <-0.338604, 0, -0.611396> }
  triangle { <-0.975, 0, 0.025>, <-0.338604, 0, -0.611396>, <-0.075000, 0, 0.025000> }
  pigment { rgb <1, 0.8, 0.4> }
}
intersection {
  mesh {
  triangle { <1.025, 0, 0.025>, <1.925000, 0, 0.025000>, <1.661396, 0, 0.661396> }
  triangle { <1.025, 0, 0.025>, <1.661396, 0, 0.661396>, <1.025000, 0, 0.925000> }
  triangle { <1.025, 0, 0.025>, <1.025000, 0, 0.925000>, <0.388604, 0, 0.661396> }
  triangle { <1.025, 0, 0.025>, <0.388604, 0, 0.661396>, <0.125000, 0, 0.025000> }
  triangle { <1.025, 0, 0.025>, <0.125000, 0, 0.025000>, <0.388604, 0, -0.611396> }
  triangle { <1.025, 0, 0.025>, <0.388604, 0, -0.611396>, <1.025000, 0, -0.875000> }
  triangle { <1.025, 0, 0.025>, <1.025000, 0, -0.875000>, <1.661396, 0, -0.611396> }
  triangle { <1.025, 0, 0.025>, <1.661396, 0, -0.611396>, <1.925000, 0, 0.025000> }
  }
  box { <0.3, -0.5, -0.7>, <1.75, 0.5, 0.75> }
  pigment { rgb <0.5, 0.8, 1> }
}
