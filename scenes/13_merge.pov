// union keeps the inner surfaces, merge removes them: two transparent sphere pairs.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 0, 0> }
light_source { <3, 6, -6> color rgb 1 }
plane { y, -1 pigment { checker color rgb 0.9 color rgb 0.3 } }
plane { z, 3 pigment { color rgb <0.3, 0.5, 0.8> } }
#declare Pair = union { sphere { <-0.45, 0, 0>, 0.7 } sphere { <0.45, 0, 0>, 0.7 } }
union { sphere { <-0.45, 0, 0>, 0.7 } sphere { <0.45, 0, 0>, 0.7 }
        pigment { color rgbt <1, 0.5, 0.3, 0.6> } translate x * -1.3 }
merge { sphere { <-0.45, 0, 0>, 0.7 } sphere { <0.45, 0, 0>, 0.7 }
        pigment { color rgbt <1, 0.5, 0.3, 0.6> } translate x * 1.3 }
