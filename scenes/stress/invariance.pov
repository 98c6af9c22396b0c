// STRESS: position and scale invariance. A sphere, a box, a torus and a
// checkered plane with cast shadows and a highlight. compare.stress renders
// twins of this scene with everything (camera, light, objects) moved by
// `StressT`: translated 1e5 and 1e6 units from the origin, scaled by 1e-4
// and by 1e4 (and, for information, translated 1e7 -- POV-Ray's limit).
// EXPECT: a stable renderer gives the same image for every twin (>= 99.95%
// of pixels within 2/255 of the origin twin); no pixel is NaN or infinite;
// no shadow or highlight is lost or gained. The horizon is kept out of view
// so that the 1e7 far limit does not cut the plane in the x1e4 twin.
#version 3.7;
#ifndef (StressT) #declare StressT = transform { scale 1 } #end
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -5> look_at <0, 0.5, 0> angle 50 transform StressT }
light_source { <5, 8, -6> color rgb 1 transform StressT }
background { color rgb <0.1, 0.1, 0.2> }
plane { y, 0 pigment { checker color rgb 1 color rgb <0.2, 0.3, 0.4> } transform StressT }
sphere { <0, 1, 0>, 1 pigment { color rgb <1, 0.4, 0.1> } finish { phong 0.5 } transform StressT }
box { <-2.5, 0, -0.5>, <-1.5, 1, 0.5> pigment { color rgb <0.2, 0.8, 0.3> } transform StressT }
torus { 0.6, 0.2 rotate 60*x translate <2, 0.8, 0> pigment { color rgb <0.3, 0.4, 1> } transform StressT }
