// Light sources carried by what holds them: a declared lamp (a light and its shade) placed twice as
// object { Lamp }, one placement through a matrix; a union of lights turned with it; a light_group
// lighting only its own members; bounded_by boxes around the lamps; declared materials (texture and
// interior) on the objects they light.
#version 3.7;
global_settings { assumed_gamma 1 }
#declare Warm = light_source { <0, 0.6, 0>, rgb <1, 0.8, 0.5> fade_distance 2 fade_power 2 }
#declare Lamp = union {
  light_source { Warm }
  cylinder { 0, 0.5*y, 0.05 pigment { rgb 0.4 } }
  cone { 0.7*y, 0.3, 0.95*y, 0.15 open pigment { rgb <0.9, 0.9, 0.7> } finish { ambient 0.6 } }
  bounded_by { box { <-0.35, 0, -0.35>, <0.35, 1, 0.35> } }
}
#declare Stone = material { texture { pigment { rgb <0.7, 0.7, 0.75> } finish { phong 0.3 } } }
#declare Glass = material { texture { pigment { rgbf <0.8, 1, 0.9, 0.8> } finish { phong 0.8 } }
                            interior { ior 1.4 } }
camera { location <0, 3, -6> look_at <0, 0.6, 0> angle 55 }
background { rgb 0.05 }
plane { y, 0 material { Stone } }
object { Lamp translate <-1.6, 0, 0.5> }
object { Lamp matrix <1, 0, 0, 0.2, 1, 0, 0, 0, 1, 1.6, 0, 0.5> }
union {
  light_source { <0, 2.5, -1>, rgb <0.3, 0.3, 0.5> }
  light_source { <0, 2.5, 1>, rgb <0.3, 0.5, 0.3> }
  sphere { <0, 0.6, 0>, 0.5 material { Glass } }
  rotate 30*y
}
light_group {
  light_source { <0, 3, -3>, rgb <1, 0.3, 0.3> }
  box { <-0.3, 0, -0.3>, <0.3, 0.6, 0.3> rotate 20*y translate <0, 0, -1.6> pigment { rgb 1 } }
  global_lights off
}
