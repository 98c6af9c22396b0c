// A recursive macro building a sphereflake of depth 4 (9 children per sphere: 7381 spheres).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -4.2> look_at <0, 0.1, 0> angle 45 }
light_source { <-4, 6, -5> color rgb 1 }
light_source { <5, 3, -3> color rgb 0.3 shadowless }
background { color rgb <0.1, 0.12, 0.2> }
#declare Ratio = 1 / 3;
// Children of a sphere at C (radius R) whose parent lies along -Dir: 6 around, 3 on top.
#macro Flake(C, R, Dir, Depth)
  sphere { C, R }
  #if (Depth > 0)
    #local Side = vnormalize(vcross(Dir, (abs(Dir.x) < 0.9 ? x : z)));
    #local Up = vcross(Side, Dir);
    #local I = 0;
    #while (I < 9)
      #if (I < 6)
        #local A = I * 60;
        #local E = 0;
      #else
        #local A = I * 120 + 30;
        #local E = 55;
      #end
      #local Ca = cos(radians(A)); #local Sa = sin(radians(A));
      #local Ce = cos(radians(E)); #local Se = sin(radians(E));
      #local D = vnormalize((Side * Ca + Up * Sa) * Ce + Dir * Se);
      #local R2 = R * Ratio;
      Flake(C + D * (R + R2), R2, D, Depth - 1)
      #local I = I + 1;
    #end
  #end
#end
union {
  Flake(<0, 0, 0>, 1, y, 4)
  pigment { color rgb <0.85, 0.75, 0.6> }
  finish { phong 0.6 phong_size 60 }
  rotate y * 20
}
plane { y, -1 pigment { checker color rgb 0.35 color rgb 0.6 scale 0.5 } }
