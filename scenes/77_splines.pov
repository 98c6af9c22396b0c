// Splines: one set of keys drawn by each method (linear, quadratic, cubic, natural) as a row of
// beads, the cubic's key points marked; a copied spline with a key added, called with another
// method; a spline built by a #for loop inside the block; a spline function as a pigment.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -11> look_at <0, 0.2, 0> angle 48 }
light_source { <-6, 10, -8> color rgb 1 }
light_source { <5, 4, -6> color rgb 0.3 shadowless }
plane { y, -2.2 pigment { checker color rgb 0.75 color rgb 0.55 scale 0.8 } finish { ambient 0.1 } }

#declare Keys = spline {
  -1.0, <-4.5, 0.0, 0>
   0.0, <-3.0, 1.2, 0>
   0.6, <-1.0, -0.4, 0>
   1.5, < 1.0, 0.9, 0>
   2.2, < 2.5, -0.2, 0>
   3.0, < 4.5, 0.8, 0>
}
#macro Beads(S, Lift, Colour)
  #for (I, 0, 40)
    #local T = -1.3 + I * 4.6 / 40;
    sphere { S(T) + Lift * y, 0.11 pigment { color Colour } finish { phong 0.4 } }
  #end
#end
#declare Quadratic = spline { Keys quadratic_spline }
#declare Natural = spline { Keys natural_spline }
Beads(Keys, 2.4, rgb <0.9, 0.2, 0.15>)
Beads(Quadratic, 0.8, rgb <0.95, 0.7, 0.1>)
Beads(spline { Keys cubic_spline }, -0.8, rgb <0.2, 0.7, 0.25>)
Beads(Natural, -2.4, rgb <0.2, 0.4, 0.95>)
#for (I, 0, 5)        // the keys themselves, on the cubic's row
  #local K = array[6] { -1.0, 0.0, 0.6, 1.5, 2.2, 3.0 }
  box { Keys(K[I]) - 0.16 - 0.8 * y, Keys(K[I]) + 0.16 - 0.8 * y pigment { color rgb 1 } }
#end

// a copy with one more key and its own method
#declare More = spline { Keys natural_spline 3.6, <4.0, 2.5, 1> }
#for (I, 0, 24)
  sphere { More(2.2 + I * 1.6 / 24) + <0.2, 1.8, -1>, 0.08 pigment { color rgb <0.8, 0.3, 0.9> } }
#end

// a spline filled in by a loop, with five numbers per key: the position and a colour's two channels
#declare Ring = spline { cubic_spline
  #for (A, -60, 420, 60)
    A, <2.5 * cos(radians(A)), 0.9 * sin(radians(A)), 3, A / 360, 1 - A / 360>
  #end
}
#for (A, 0, 360, 12)
  #local V = Ring(A);
  sphere { <V.x, V.y, V.z> + <-4, -1.2, 2>, 0.14 pigment { color rgb <V.t, 0.5, 1 - V.t> } }
#end

// a spline function sampled by a pigment: a ramp of greys across a tile
#declare Ramp = function { spline { natural_spline 0, 0.1, 0.5, 0.9, 1, 0.3 } }
box { <0, 0, 0>, <1, 1, 0.05>
  pigment { function { Ramp(x).x } color_map { [0 rgb 0] [1 rgb 1] } }
  finish { ambient 0.6 diffuse 0.4 }
  scale <3, 1.2, 1> translate <1.2, -2.1, 2.5> }
