// a declared light_group placed three times: each placement's objects lit by its own
// placement's light (moved with it), the textures copied per placement as POV-Ray copies a
// declared object at every use; one placement turned, one inside a union with a plain object.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -10> look_at <0, 0.6, 0> angle 48 }
light_source { <-15, 25, -20> rgb 0.6 }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.4 } finish { diffuse 0.8 ambient 0.05 } }
#declare Lamp = light_group {
  light_source { <0.8, 2.5, -1.5> rgb <1, 0.4, 0.2> }
  sphere { <0, 0.8, 0>, 0.8 pigment { rgb 1 } finish { phong 0.6 } }
  box { <-0.3, 0, -1.4>, <0.3, 0.4, -0.8> pigment { rgb <0.4, 0.9, 0.4> } }
}
object { Lamp translate <-3, 0, 0> }
object { Lamp rotate 60*y }
union { object { Lamp translate <3, 0, 0.5> } cylinder { <3, 0, -2>, <3, 1.2, -2>, 0.3 pigment { rgb 1 } } }
