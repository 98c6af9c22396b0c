// A sphere displaced by a product of sines: a bumpy isosurface that needs a higher max_gradient.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -4.5> look_at <0, 0, 0> angle 45 }
light_source { <-4, 7, -5> color rgb 1 }
plane { y, -1.3 pigment { color rgb 0.75 } }
#declare Bump = 0.08;
#declare Freq = 8;
isosurface {
  function { sqrt(x*x + y*y + z*z) - 1 + Bump * sin(Freq*x) * sin(Freq*y) * sin(Freq*z) }
  contained_by { sphere { 0, 1.15 } }
  accuracy 0.002
  max_gradient 2.5
  pigment { color rgb <0.9, 0.7, 0.2> } finish { phong 0.5 }
}
