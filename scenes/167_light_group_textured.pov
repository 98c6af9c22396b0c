// A texture given to an object holding a light_group whose objects have none: they take it, as
// POV-Ray's Post_Process hands a parent's texture to each child without one (still lit by their
// group's light alone).  The declared group is placed three times: with a pigment, with a layered
// texture inside a union that also holds a plain sphere, and bare (its objects the default).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -10> look_at <0, 0.6, 0> angle 48 }
light_source { <-15, 25, -20> rgb 0.5 }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.4 } finish { diffuse 0.8 ambient 0.05 } }
#declare Lamp = light_group {
  light_source { <0.8, 2.5, -1.5> rgb <1, 0.6, 0.3> }
  sphere { <0, 0.8, 0>, 0.8 }
  box { <-0.3, 0, -1.4>, <0.3, 0.4, -0.8> scale <1, 1.5, 1> }
  cylinder { <0.6, 0, -0.6>, <0.6, 1.4, -0.6>, 0.15 pigment { rgb <0.4, 0.9, 0.4> } }
}
object { Lamp pigment { rgb <0.3, 0.6, 1> } finish { phong 0.6 } translate <-3, 0, 0> }
union {
  object { Lamp rotate 40*y }
  sphere { <0, 2.2, 0.5>, 0.4 }
  texture { pigment { gradient y colour_map { [0 rgb <1, 0.9, 0.3>] [1 rgb <1, 0.3, 0.3>] } scale 0.5 } }
  texture { pigment { checker rgbt <0.1, 0.1, 0.1, 1> rgb 0.2 scale 0.3 } }
}
object { Lamp translate <3, 0, 0.5> }
