// looks_like: an object that shows where a light is, placed at the light's location when it is read,
// then its own modifiers, then the light's later transforms; it casts no shadow.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 1, 0> }
#declare Bulb = sphere { 0, 0.3 pigment { color rgb <1, 1, 0.7> } finish { ambient 1 diffuse 0 } }
light_source { <0, 0, 0> color rgb 1 looks_like { Bulb scale <1, 1.5, 1> } translate <-1, 3, 0> }
light_source { <2, 2, -1> color rgb 0.5 looks_like { box { -0.2, 0.2 pigment { color rgb <0.3, 1, 0.3> } finish { ambient 0.8 } } rotate 30*y } }
plane { y, 0 pigment { color rgb 0.8 } }
sphere { <0.5, 0.7, 0.5>, 0.7 pigment { color rgb <0.9, 0.3, 0.3> } }
