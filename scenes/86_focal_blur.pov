// Focal blur: a row of spheres going away, the middle one in focus (aperture, blur_samples
// with a least and a most, focal_point, confidence, variance; tracer/focal_blur.py).
global_settings { assumed_gamma 1.0 }
camera {
  location <-1.5, 1.2, -5> look_at <0.5, 0.3, 2> angle 45
  aperture 0.5 blur_samples 8, 37 focal_point <0, 0.5, 2> confidence 0.95 variance 1/300
}
light_source { <-10, 20, -15> color rgb 1 }
background { color rgb <0.3, 0.4, 0.6> }
plane { y, 0 pigment { checker color rgb 0.9 color rgb <0.3, 0.2, 0.1> } }
#for (I, 0, 6)
  sphere { <I - 3 + 0.5 * I, 0.5, -2 + 2 * I>, 0.5
           pigment { color rgb <0.9 - 0.12 * I, 0.3, 0.2 + 0.1 * I> } finish { phong 0.6 } }
#end
