// light_group: lights that light only the objects grouped with them.  A red light for the left
// sphere alone (the floor and the rest stay dark to it; layered textures and a texture_map too), a blue spotlight for a CSG piece with
// global_lights on, a group moved and turned with its light, an object without a texture of its
// own, a union of lights inside a group (POV-Ray makes those global), and shadows: every object
// shadows every light, in a group or not.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#default { pigment { rgb 0.75 } }
camera { location <0, 5, -10> look_at <0, 0.6, 0> angle 48 }

light_source { <-15, 25, -20> rgb 0.7 }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.4 } finish { diffuse 0.8 ambient 0.05 } }

// lit by the red light only: no global light reaches it
light_group {
  light_source { <10, 8, -12> rgb <1, 0.25, 0.2> }
  sphere { <-2.6, 1, 0>, 1 pigment { rgb 1 } finish { phong 0.5 } }
  // layered textures and texture maps: each layer lit by the group's light
  box { <-4.2, 0, 1.2>, <-3, 1.2, 2.4>
        texture { gradient y texture_map { [0 pigment { rgb 1 }] [1 pigment { rgb <0.3, 1, 0.3> }] } } }
  sphere { <-4, 0.5, -1.5>, 0.5 texture { pigment { rgb 1 } }
           texture { pigment { checker rgbt <0, 0, 1, 0> rgbt 1 scale 0.25 } } }
}

// a spotlight and the global lights; the box in front shadows it from the group's light
light_group {
  light_source { <2, 9, -6> rgb <0.3, 0.4, 1> spotlight point_at <0, 0.5, 0.5> radius 12 falloff 20 }
  difference {
    box { <-0.9, 0, -0.4>, <0.9, 1.6, 1.4> }
    cylinder { <0, 0.8, -1>, <0, 0.8, 2>, 0.55 }
    pigment { rgb <1, 0.95, 0.8> }
  }
  global_lights on
}
box { <-0.5, 2.6, -2.2>, <0.5, 2.8, -1.4> pigment { rgb <0.2, 0.8, 0.2> } }

// moved and turned with its light; the sphere has no texture of its own (POV-Ray's default)
light_group {
  light_source { <0, 6, -4> rgb <1, 0.9, 0.4> }
  sphere { <0, 0.7, 0>, 0.7 }
  cone { <1.1, 0, 0.6>, 0.5, <1.1, 1.4, 0.6>, 0 pigment { rgb <0.9, 0.6, 1> } }
  global_lights off
  rotate 30*y
  translate <2.8, 0, -0.5>
}

// a union of lights inside a group is not the group's: its light is global and lights the floor
light_group {
  union { light_source { <-6, 4, -8> rgb <0.15, 0.3, 0.15> } }
  light_source { <0, 5, -5> rgb 0.8 }
  torus { 0.5, 0.18 rotate 90*x translate <-1.2, 0.7, -2.2> pigment { rgb <1, 0.5, 0.2> } }
}
