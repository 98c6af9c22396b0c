// A declared object is stored once and placed many times: a ring of instances of a small union.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -9> look_at <0, 0, 0> }
light_source { <-5, 10, -6> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
#declare Post = union {
  cylinder { 0, y * 1.2, 0.15 }
  sphere { y * 1.35, 0.3 pigment { color rgb <1, 0.8, 0.2> } }
  box { <-0.3, 0, -0.3>, <0.3, 0.1, 0.3> }
  pigment { color rgb <0.3, 0.4, 0.9> }
}
#declare Ring = union {
  #for (I, 0, 11)
    object { Post translate x * 3 rotate y * I * 30 }
  #end
}
object { Ring }
object { Ring scale 0.4 rotate y * 15 translate y * 0.01 pigment { color rgb <0.9, 0.2, 0.2> } }
