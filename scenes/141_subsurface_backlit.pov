// povc: options="+WT1" reason="subsurface light's numbers are handed out in the order one render thread shades"
// Subsurface light transport through thin objects: a slab and a disc-shaped lens lit from behind
// glow where the light comes through (the dipole's samples on the back faces), the slab's front
// face turned away from the light.  A light group lights the lens only.
#version 3.7;
global_settings { assumed_gamma 1.0 mm_per_unit 10 subsurface { samples 50, 10 } ambient_light 0.2 }
camera { location <0, 0.5, -5> look_at <0, 0.4, 0> angle 45 }
light_source { <0, 3, 6> color rgb 1.5 }
plane { y, -1 pigment { color rgb 0.4 } }
box { <-1.8, -0.6, -0.08>, <-0.2, 1.4, 0.08>
  pigment { color rgb <0.3, 0.8, 0.5> }
  finish { diffuse 0.9 subsurface { translucency <1.5, 3, 2> } }
  interior { ior 1.3 }
}
light_group {
  light_source { <4, 1, 4> color rgb <1, 0.8, 0.6> }
  sphere { <1.1, 0.4, 0>, 0.8 scale <1, 1, 0.25>
    pigment { color rgb <0.9, 0.9, 0.95> }
    finish { diffuse 0.8 subsurface { translucency 2 } }
    interior { ior 1.6 }
  }
}
