// material_map: an image's pixels choose whole textures (POV-Ray 3.7's material_map).
// matmap_index.png: a 14x8 palette PNG of indices 0..6 in 2x2 cells (index 5, the count of
// five textures, gives the last one; 6 wraps to 6 mod 5 = 1); matmap_red.png: a 4x3 RGB PNG
// whose red channel (0..3, read as stored) is the texture number, its green and blue noise.
// Left: planar on a box, with the entries' own transforms in the map's space and a layered
// identifier among them. Middle: spherical (map_type 1), once on a plane behind (texture 0 off
// the image). Right: the RGB image on a rotated box, and the palette image interpolated
// (interpolate 2: the indices blended, truncated) on a small sphere.
// (Not shown: an RGB image interpolated. POV-Ray blends the index -1 of its pixels too, and
// where the weights add up to just above -1 the index truncates to 0 and picks texture 0: povc
// does the same, but which pixels those are hangs on the last bits of the hit point.)
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 1.5, -9> look_at <0, 0, 0> angle 46 }
light_source { <-6, 9, -10> color rgb 1 }
light_source { <6, 3, -8> color rgb 0.3 shadowless }
background { color rgb <0.1, 0.12, 0.15> }

#declare Red = texture { pigment { rgb <0.9, 0.15, 0.1> } finish { phong 0.6 } }
#declare Green = texture { pigment { checker rgb <0.1, 0.7, 0.2> rgb 1 scale 0.1 } }
#declare Blue = texture { pigment { rgb <0.1, 0.2, 0.9> } normal { bumps 0.6 scale 0.05 } }
#declare Gold = texture { pigment { rgb <1, 0.75, 0.2> } finish { specular 0.8 roughness 0.01 reflection 0.2 } }
#declare Striped = texture { pigment { rgb 0.9 } }
                   texture { pigment { gradient x color_map { [0.5 rgbt 1] [0.5 rgb <0.5, 0, 0.5>] } scale 0.2 } }

box { <-1, -1, -1>, <1, 1, 1>
  texture {
    material_map { png "matmap_index.png" texture { Red } texture { Green } texture { Blue }
                   texture { Gold } texture { Striped } }
    translate <-0.5, -0.5, 0> scale 2
  }
  rotate <-15, 30, 0> translate <-2.6, 0, 0>
}

sphere { 0, 1.2
  texture {
    material_map { png "matmap_index.png" map_type 1 texture { Gold } texture { Blue } texture { Red }
                   texture { Green scale 0.5 } texture { Striped } }
    rotate 40 * y
  }
}

plane { z, 3
  texture {
    material_map { png "matmap_index.png" once texture { pigment { rgb 0.35 } } texture { Red } texture { Green }
                   texture { Blue } texture { Gold } }
    scale 4 translate <-2, 0.3, 0>
  }
}

box { <-1, -1, -1>, <1, 1, 1>
  texture {
    material_map { png "matmap_red.png" texture { Blue } texture { Gold } texture { Green }
                   texture { Red } }
    translate <-0.5, -0.5, 0> scale 2
  }
  rotate <20, -35, 10> translate <2.6, 0, 0>
}

sphere { <0, 1.9, -1>, 0.45
  texture {
    material_map { png "matmap_index.png" interpolate 2 texture { Red } texture { Green } texture { Blue }
                   texture { Gold } texture { Striped } }
    translate <-0.5, -0.5, 0> scale 0.9
  }
}
