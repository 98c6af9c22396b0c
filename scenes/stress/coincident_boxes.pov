// STRESS: two boxes sharing faces. Left: difference { box{-1,1}
// box{<-1,-1,-1>,<1,0,1>} } -- the cutter shares four side faces and the
// bottom face with the box, and its top face halves it. Right:
// intersection of the same two boxes. With `#declare Reference = 1;` each
// is replaced by the single box it equals: box{<-1,0,-1>,<1,1,1>} and
// box{<-1,-1,-1>,<1,0,1>}.
// EXPECT: images identical to the Reference twin: no sliver faces, no
// speckles where the shared faces lie, the same result every render.
#version 3.7;
#ifndef (Reference) #declare Reference = 0; #end
global_settings { assumed_gamma 1.0 }
camera { location <3, 4, -7> look_at <0, 0, 0> angle 45 }
light_source { <5, 8, -6> color rgb 1 }
background { color rgb <0.1, 0.1, 0.2> }
#if (Reference)
  box { <-1, 0, -1>, <1, 1, 1> pigment { color rgb <1, 0.5, 0.2> } translate -1.3*x }
  box { <-1, -1, -1>, <1, 0, 1> pigment { color rgb <0.3, 0.6, 1> } translate 1.3*x }
#else
  difference { box { -1, 1 } box { <-1, -1, -1>, <1, 0, 1> }
               pigment { color rgb <1, 0.5, 0.2> } translate -1.3*x }
  intersection { box { -1, 1 } box { <-1, -1, -1>, <1, 0, 1> }
                 pigment { color rgb <0.3, 0.6, 1> } translate 1.3*x }
#end
