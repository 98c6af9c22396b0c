// povc: warn-pct=99.5 reason="the julia fractal's crevices, where the march meets the surface within its precision (as in scenes 103 and 161): 99.833% at 80x60, 99.865% at 160x120"
// A julia fractal's inversion as POV-Ray 3.7 keeps it: its fractal clears it at every transform
// that reaches it (even by 0) and at the end of its own block.  Back row, left to right: a slab
// minus the fractal (carved: nothing transforms the difference after); the same difference
// rotated by 0 (the slab and the fractal intersected); the fractal written with inverse in an
// intersection (lost: the two intersected).  Front row: object { J translate inverse } in an
// intersection (kept: the slab minus the fractal), object { J inverse translate } (lost); and a
// long slab minus the fractal, cut to the fractal's box (POV-Ray bounds CSG by it, inverted or not).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5.5, -8.5> look_at <0, 0, 0.4> angle 55 }
light_source { <-4, 9, -6> color rgb 1 }
light_source { <5, 3, -4> color rgb <0.4, 0.4, 0.35> }
background { rgb <0.15, 0.2, 0.3> }
plane { y, -0.8 pigment { checker rgb 0.4 rgb 0.6 scale 0.7 } }

#declare J = julia_fractal { <-0.083, 0.0, -0.83, -0.025> quaternion sqr max_iteration 6 precision 15 }
#macro Slab(P) box { <-1.1, -0.3, -1.1> + P, <1.1, 0.3, 1.1> + P } #end
#declare A = <-2.6, 0, 1.6>;
#declare B = <0, 0, 1.6>;
#declare C = <2.6, 0, 1.6>;
#declare D = <-2.6, 0, -1.3>;
#declare E = <0, 0, -1.3>;
#declare F = <2.6, 0, -1.3>;

difference { Slab(A) object { J translate A } pigment { rgb <1, 0.85, 0.4> } }
difference { Slab(B) object { J translate B } pigment { rgb <1, 0.85, 0.4> } rotate 0 }
intersection {
  Slab(C)
  julia_fractal { <-0.083, 0.0, -0.83, -0.025> quaternion sqr max_iteration 6 precision 15 translate C inverse }
  pigment { rgb <0.5, 0.8, 0.9> }
}
intersection { Slab(D) object { J translate D inverse } pigment { rgb <0.9, 0.5, 0.7> } }
intersection { Slab(E) object { J inverse translate E } pigment { rgb <0.6, 0.9, 0.5> } }
difference {
  box { <-1.3, -0.2, -2.5> + F, <1.3, 0.2, 2.5> + F }
  object { J scale 0.8 translate F }
  pigment { rgb <0.8, 0.7, 1> }
}
