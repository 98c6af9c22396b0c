// The objects every camera test scene shows: a checkered floor, three spheres, a box, a sky gradient.
light_source { <-20, 40, -30> color rgb 1 }
light_source { <30, 20, -10> color rgb 0.4 }
background { color rgb <0.2, 0.3, 0.5> }
plane { y, -1 pigment { checker color rgb 1 color rgb <0.2, 0.5, 0.2> } finish { diffuse 0.8 ambient 0.2 } }
sphere { <0, 0, 3>, 1 pigment { color rgb <0.9, 0.2, 0.2> } finish { phong 0.5 } }
sphere { <-3, 0, 1>, 1 pigment { color rgb <0.2, 0.3, 0.9> } }
sphere { <3, 0.5, 0>, 1.5 pigment { color rgb <0.9, 0.8, 0.1> } }
box { <-1, -1, -1>, <1, 1, 1> rotate 30*y translate <1, 0, -5> pigment { color rgb <0.6, 0.2, 0.7> } }
sphere { <0, 6, 2>, 1 pigment { color rgb <0.1, 0.8, 0.8> } }
