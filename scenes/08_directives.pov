// #declare, #local, #while, #for, #if, and a recursive #macro.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -9> look_at <0, 0, 0> }
light_source { <-3, 10, -6> color rgb 1 }
plane { y, -0.5 pigment { color rgb 0.7 } }
#declare Count = 12;
#declare I = 0;
#while (I < Count)
  #declare A = I * 360 / Count;
  sphere { <3, 0, 0>, 0.35 rotate y*A
    pigment { color rgb <(mod(I, 3) = 0), (mod(I, 3) = 1), (mod(I, 3) = 2)> * 0.8 + 0.1 } }
  #declare I = I + 1;
#end
#for (J, 0, 3)
  box { -0.2, 0.2 translate <J - 1.5, 0, -1.5> pigment { color rgb <1, J / 3, 0> } }
#end
#macro Tower(Level, Radius)
  sphere { <0, Level * 0.6, 0>, Radius pigment { color rgb <0.2, 0.4 + Level * 0.1, 1> } }
  #if (Level < 4)
    Tower(Level + 1, Radius * 0.75)
  #end
#end
Tower(0, 0.8)
