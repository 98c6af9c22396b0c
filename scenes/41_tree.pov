// A branching tree from a recursive macro: each branch spawns three smaller ones (depth 6).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -9> look_at <0, 2.5, 0> angle 50 }
light_source { <-5, 10, -8> color rgb 1 }
plane { y, 0 pigment { color rgb <0.5, 0.6, 0.4> } }
#macro Branch(Base, Dir, Len, Radius, Depth)
  #local Tip = Base + Dir * Len;
  cylinder { Base, Tip, Radius pigment { color rgb <0.45, 0.3, 0.15> } }
  #if (Depth > 0)
    #local Side = vnormalize(vcross(Dir, <0.3, 0, 1>));
    #for (K, 0, 2)
      #local NewDir = vnormalize(vaxis_rotate(vaxis_rotate(Dir, Side, 35), Dir, K * 120 + Depth * 25));
      Branch(Tip, NewDir, Len * 0.7, Radius * 0.65, Depth - 1)
    #end
  #else
    sphere { Tip, Len * 0.6 pigment { color rgb <0.2, 0.6, 0.2> } }
  #end
#end
Branch(<0, 0, 0>, y, 1.8, 0.18, 6)
