// Normal patterns: bumps, dents and wrinkles tilting the shading normal (one scaled, some reflective).
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 1.6, -5.2> look_at <0, 0.6, 0> }
light_source { <5, 8, -6> color rgb 1 }
light_source { <-6, 4, -3> color rgb 0.3 }

// bumps, finely scaled, with a highlight
sphere { <-1.7, 0.8, 0>, 0.8
  pigment { color rgb <1, 0.4, 0.3> }
  normal { bumps 0.8 scale 0.2 }
  finish { phong 0.6 phong_size 30 }
}

// dents inside a texture, the whole object squashed after the texture
sphere { 0, 0.8
  texture {
    pigment { color rgb <0.3, 0.8, 0.4> }
    normal { dents 2 scale 0.3 }
    finish { specular 0.4 roughness 0.02 }
  }
  scale <0.9, 1.1, 1>
  translate <0, 0.88, 0>
}

// wrinkles with reflection
sphere { <1.7, 0.8, 0>, 0.8
  pigment { color rgb <0.4, 0.5, 1> }
  normal { wrinkles 1 scale 0.5 }
  finish { reflection 0.4 phong 0.3 }
}

// a bumpy, reflective floor
plane { y, 0
  pigment { color rgb 0.8 }
  normal { bumps 0.4 bump_size 0.3 scale <0.5, 0.5, 1.5> rotate 30*y }
  finish { reflection 0.3 }
}
