// STRESS: coincident faces in difference. difference { box{-1,1}
// cylinder{-z,z,0.5} }: the cylinder's caps lie exactly in the box's front
// and back faces; and a pocket box{<-0.4,-0.4,-1>,<0.4,0.4,0>} cut into the
// top box shares the box's front face. With `#declare Reference = 1;` the
// cutters are made 1% longer, so nothing is coincident any more.
// EXPECT: the hole and the pocket are clean (no speckles of the front face
// inside them), the same every time, and the image equals the Reference
// twin (the coplanar disc and square are removed either way).
#version 3.7;
#ifndef (Reference) #declare Reference = 0; #end
#declare E = (Reference ? 0.01 : 0);
global_settings { assumed_gamma 1.0 }
camera { location <2.5, 3, -6> look_at <0, 0.6, 0> angle 45 }
light_source { <4, 6, -8> color rgb 1 }
background { color rgb <0.1, 0.1, 0.2> }
difference {
  box { -1, 1 }
  cylinder { -z*(1 + E), z*(1 + E), 0.5 }
  pigment { color rgb <1, 0.5, 0.2> }
  translate -1.2*x
}
difference {
  box { -1, 1 }
  box { <-0.4, -0.4, -1 - E>, <0.4, 0.4, 0> }
  pigment { color rgb <0.3, 0.8, 0.4> }
  translate <1.3, 1, 1>
}
