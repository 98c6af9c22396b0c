// Light sources inside unions (POV-Ray's light_source in CSG): a union of lights only, moved by
// its transforms; a declared lamp (a light with its shade) placed twice, each placement carrying
// its light; a light in an intersection (POV-Ray's CSG passes over it).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.5, 0> angle 50 }

plane { y, 0 pigment { checker rgb 0.8 rgb 0.3 } finish { diffuse 0.8 ambient 0.05 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.9, 0.9> } finish { phong 0.6 } }

// three coloured lights, swung together
union {
  light_source { <-2, 0, 0> color rgb <0.5, 0.1, 0.1> }
  light_source { < 0, 2, 0> color rgb <0.1, 0.5, 0.1> }
  light_source { < 2, 0, 0> color rgb <0.1, 0.1, 0.5> }
  pigment { rgb 1 }
  translate -8*z
  rotate 40*x
}

#declare Lamp = union {
  light_source { <0.5, 2.3, -0.3> color rgb 0.6 fade_distance 3 fade_power 2 }
  cone { <0, 2.5, 0>, 0.15, <0, 2.9, 0>, 0.05 pigment { rgb <0.8, 0.6, 0.2> } }
  cylinder { <0, 0, 0>, <0, 2.5, 0>, 0.05 pigment { rgb 0.4 } }
}
object { Lamp translate <-2.5, 0, 1> }
object { Lamp rotate 20*z translate <2.5, 0, 1> }

intersection {
  box { <-0.5, 0, -0.5>, <0.5, 0.6, 0.5> }
  sphere { <0, 0.3, 0>, 0.7 }
  light_source { <0, 3, -2> color rgb 0.25 }
  pigment { rgb <0.3, 0.5, 0.9> }
  translate <0, 0, -2.5>
}
