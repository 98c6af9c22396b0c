// A light inside its photon target's bounding sphere: a wide glass slab hangs below a lamp that
// sits within the slab's bounding sphere (not within the slab).  POV-Ray then shoots over the
// whole sphere of directions, its spacing divided by the distance to the sphere's centre as
// anywhere (tracer/photons/emission.py); the photons spread thin and far over the floor, and
// most gathers there fill and overflow their heap, so the image follows POV-Ray's walk of its kd-tree (tracer/photons/
// kd_search.py: 100% of pixels within 2/255 at 160x120, 92.8% with the exact nearest photons).
// The slab collects no photons itself (collect off): with photons on two planes the tree is laid
// out by their heights too, where the last bit of a floor hit's height (0 or +-1e-16) still
// differs from POV-Ray's and moves near photons in the tree (97.2% with collect on).
#version 3.7;
global_settings { assumed_gamma 1.0 photons { spacing 0.02 radius 0.2 } }
camera { location <0, 3, -5> look_at <0, 0.5, 0> angle 40 }
light_source { <0.3, 1.2, 0.2> color rgb 1 }
plane { y, 0 pigment { color rgb <0.9, 0.85, 0.8> } finish { diffuse 0.8 ambient 0.1 } }
box { <-1.5, 0.6, -1.5>, <1.5, 0.7, 1.5>
  pigment { color rgbf <1, 1, 1, 0.95> } finish { ambient 0 diffuse 0 }
  interior { ior 1.5 } photons { target refraction on reflection off collect off } }
