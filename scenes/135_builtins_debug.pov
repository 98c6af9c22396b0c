// Built-ins and strings printed with #debug, each line compared with POV-Ray's own #debug output
// (tests/test_builtins_scene.py): component access on array elements, function and spline results
// and colours, #for/#while/#break/#switch/#undef, rand/seed, math, vector, string, colour-modifier
// and function-constant built-ins, trace/inside/extents; the picture shows spheres placed by them.
#version 3.7;
global_settings { assumed_gamma 1 }
#include "colors.inc"
#include "functions.inc"
#macro P(S) #debug concat("|", S, "\n") #end
#macro V(X) P(vstr(5, X, ",", 0, 4)) #end
#macro F(X) P(str(X, 0, 4)) #end
#declare A = array[3] {<1,2,3>, <4,5,6>, <7,8,9>}
F(A[1].y) F(A[2].z + A[0].x)
#declare Fn = function { transform { translate <1,2,3> } }
F(Fn(1,1,1).y) F(Fn(0,0,0).z)
#declare Sp = spline { cubic_spline -1, <0,0,0> 0, <1,1,0> 1, <2,0,0> 2, <3,1,0> }
V(Sp(0.5)) F(Sp(0.25).x) V(Sp(0.5, linear_spline))
#declare C = rgbft <0.1,0.2,0.3,0.4,0.5>;
F(C.red) F(C.filter) F(C.transmit) F(C.gray) F(C.t)
#for (I, 3, 0, -1.5) F(I) #end
#declare I = 0;
#while (1) #declare I = I + 1; #if (I > 3) #break #end #end F(I)
#switch (2.5) #range (1, 2) P("r12") #break #range (2, 3) P("r23") #case (2.5) P("c") #break #else P("else") #end
#declare X = 5; #undef X #ifdef (X) P("def") #else P("undef") #end
#declare R = seed(42); F(rand(R)) F(rand(R)) F(rand(R))
F(vturbulence(2, 0.5, 6, <0.3, 0.4, 0.5>).x)
V(vaxis_rotate(<1,0,0>, <0,1,1>, 33))
V(vrotate(<1,2,3>, <10,20,30>))
F(strcmp("abc", "abd")) F(strlen("hello")) P(strupr("aBc")) P(concat("a", str(1.5, 6, 2), "b"))
P(str(-1.23456, -10, 3)) P(vstr(2, <1,2,3>, "|", 5, 1))
F(select(-1, 1, 2, 3)) F(select(0, 1, 2, 3)) F(select(1, 1, 2))
F(bitwise_xor(12, 10)) F(div(-7, 2)) F(mod(-7, 2)) F(int(-2.5)) F(floor(-2.5)) F(ceil(-2.5))
F(asc("A")) P(chr(66)) F(val("12.5abc"))
#declare Obj = sphere { 0, 1 }
F(inside(Obj, <0.5,0,0>)) F(inside(Obj, <1.5,0,0>))
#declare N = <0,0,0>; #declare Pt = trace(Obj, <0,0,-5>, z, N); V(Pt) V(N)
V(min_extent(Obj)) V(max_extent(Obj))
F(f_sphere(1, 0, 0, 0.5)) F(f_noise3d(0.3, 0.4, 0.5)) F(f_agate(0.3, 0.4, 0.5))
V(eval_pigment(pigment { checker Red, Blue }, <0.5, 0.5, 0.5>))
#declare PF = function { pigment { gradient x color_map { [0 Red] [1 Blue] } } }
F(PF(0.25, 0, 0).red) F(PF(0.25, 0, 0).blue)
#declare PatF = function { pattern { checker } }
F(PatF(0.5, 0.5, 0.5)) F(PatF(1.5, 0.5, 0.5))
F(dimensions(A)) F(dimension_size(A, 1))
#declare B = array[2][2] {{1,2},{3,4}} F(B[1][0])
F(defined(B)) F(defined(Nope))
#if (strcmp("a","b") < 0 & 1) P("lt") #end
F(1e-5) P(str(123456789.123, 0, 3)) P(str(1/3, 0, -1))
F(clock) F(clock_on) F(initial_frame) F(final_clock)
F(image_width) F(image_height)
F(version)
#version 3.5;
F(version)
#version 3.7;
F(atan2(1, -1)) F(degrees(atan2(-1, -1))) F(acosh(2)) F(asinh(1)) F(atanh(0.5)) F(log(100)) F(ln(10))
F(pow(2, 0.5)) F(sqrt(2)) F(exp(1)) F(abs(-3)) F(max(1, 5, 3)) F(min(4, 2, 8)) F(radians(180))
F(vlength(<3,4,0>)) V(vnormalize(<3,4,0>)) V(vcross(x, y)) F(vdot(<1,2,3>, <4,5,6>))
F(file_exists("nope.inc"))
P(substr("hello", 2, 3)) P(strlwr("HeLLo"))
V(color 0.5*Red filter 1) V(color Red*0.5 + Blue filter 0.5) V(color -Green transmit 0.25)
#declare G1 = function(x) { 1/0 + x } #declare G2 = function(x) { 0/0 + x } P(str(G1(1), 0, -1)) P(str(G2(1), 0, -1))
P(datetime(-1.5, "%j %a %U")) P(substr("abc", 4, 0))

camera { location <0, 3, -6> look_at <0, 0.5, 0> angle 50 }
light_source { <4, 8, -6>, White }
plane { y, 0 pigment { checker rgb 0.3, rgb 0.8 } }
#declare Ground = plane { y, 0 }
#declare R = seed(7);
#for (K, 0, 7)
  #declare At = trace(Ground, <rand(R) * 4 - 2, 5, rand(R) * 4 - 2>, -y);
  sphere { At + 0.3*y, 0.3 pigment { color (inside(Obj, At + 0.3*y) ? Red : Blue) * 0.8 + 0.2 * White } }
#end
sphere { <0, 0.5, 0>, 0.5 pigment { color Sp(K/8) filter 0.3 } finish { phong 0.5 } }
