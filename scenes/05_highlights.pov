// phong, phong_size, specular, roughness, brilliance, metallic.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -8> look_at <0, 0, 0> }
light_source { <-5, 6, -6> color rgb 1 }
sphere { <-3, 1, 0>, 0.9 pigment { color rgb <0.8, 0.1, 0.1> } finish { phong 1 } }
sphere { <-1, 1, 0>, 0.9 pigment { color rgb <0.8, 0.1, 0.1> } finish { phong 0.7 phong_size 200 } }
sphere { < 1, 1, 0>, 0.9 pigment { color rgb <0.1, 0.1, 0.8> } finish { specular 0.8 roughness 0.02 } }
sphere { < 3, 1, 0>, 0.9 pigment { color rgb <0.1, 0.1, 0.8> } finish { specular 0.5 roughness 0.2 } }
sphere { <-2, -1, 0>, 0.9 pigment { color rgb <0.2, 0.7, 0.2> } finish { diffuse 0.9 brilliance 4 } }
sphere { < 0, -1, 0>, 0.9 pigment { color rgb <0.2, 0.7, 0.2> } finish { ambient 0.3 diffuse 0.4 brilliance 0.5 } }
sphere { < 2, -1, 0>, 0.9 pigment { color rgb <0.9, 0.7, 0.2> } finish { phong 0.9 metallic } }
