// More of POV-Ray 3.7's patterns (issue 17): the fractals mandel, julia and magnet with their
// exponents and exterior/interior colourings, image_pattern, density_file and the object pattern,
// slope and aoi (of the surface hit: on spheres, one with bumps, one clear and casting its shadow),
// tiling 2, 16 and 25 (hexagons; hexagons, squares and triangles; Penrose pentagons),
// pavement of triangles, squares and hexagons, as pigments and in texture and pigment maps.
// A 7 x 3 grid of tiles, each one pattern.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <2, 0, -10> look_at <2, 0, 0> right x * 14 up y * 10.5 }
light_source { <-20, 30, -60> color rgb 0.6 }
#declare Flat = finish { ambient 0.8 diffuse 0.3 }
#declare Bands = color_map { [0 rgb <0.05, 0.05, 0.2>] [0.3 rgb <0.2, 0.6, 1>] [0.6 rgb <1, 0.9, 0.3>] [1 rgb <0.6, 0, 0.1>] }
#macro Tile(Column, Row, Pig)
  box { <-0.95, -0.95, 0>, <0.95, 0.95, 0.5> pigment { Pig } finish { Flat } translate <Column * 2 - 4, 2 - Row * 2, 0> }
#end

// row 0: the Mandelbrot set (its default colours), at exponent 3 with exterior type 8, at exponent 6 with interior type 1, magnet 1 mandel
Tile(0, 0, pigment { mandel 60 scale 0.7 translate <0.3, 0, 0> })
Tile(1, 0, pigment { mandel 40 exponent 3 exterior 8, 3 color_map { Bands } scale 0.75 })
Tile(2, 0, pigment { mandel 30 exponent 6 interior 1, 1 exterior 6, 0.2 color_map { Bands } scale 0.8 })
Tile(3, 0, pigment { magnet 1 mandel 40 exterior 2, 0.4 color_map { Bands } scale 0.4 translate <0.3, 0, 0> })

// row 1: julia at exponent 2 and 4, magnet 2 julia, magnet 2 mandel with exterior type 7
Tile(0, 1, pigment { julia <0.353, 0.288>, 40 interior 4, 2 color_map { Bands } scale 0.6 })
Tile(1, 1, pigment { julia <0.6, 0.2>, 30 exponent 4 exterior 3, 1 color_map { Bands } scale 0.7 })
Tile(2, 1, pigment { magnet 2 julia <0.2, 0.3>, 30 interior 1, 0.5 color_map { Bands } scale 0.8 })
Tile(3, 1, pigment { magnet 2 mandel 30 exterior 7, 5 color_map { Bands } scale 0.5 translate <0.5, 0, 0> })

// row 2: image_pattern, density_file (trilinear), the object pattern, julia choosing whole textures
Tile(0, 2, pigment { image_pattern { png "hf_test.png" } color_map { [0 rgb <0.1, 0, 0.3>] [1 rgb <1, 0.8, 0.2>] }
                     scale 1.9 translate <-0.95, -0.95, 0> })
Tile(1, 2, pigment { density_file df3 "spiral.df3" interpolate 1 color_map { [0 rgb 0] [1 rgb <1, 1, 0>] }
                     scale 1.9 translate <-0.95, -0.95, -0.5> })
Tile(2, 2, pigment { object { union { sphere { <-0.35, 0, 0>, 0.5 } box { <0, -0.7, -1>, <0.7, 0.2, 1> } }
                     rgb <0.9, 0.5, 0.1>, rgb <0.1, 0.3, 0.9> } rotate z * 20 })
box { <-0.95, -0.95, 0>, <0.95, 0.95, 0.5>
  texture { julia <-0.8, 0.156>, 40 scale 0.9
    texture_map { [0 pigment { rgb <0, 0, 0.3> } finish { Flat }] [0.4 pigment { rgb <1, 1, 1> } finish { Flat }]
                  [1 pigment { rgb <1, 0.2, 0> } finish { phong 1 ambient 0.5 }] } }
  translate <2, -2, 0> }

// column 4: slope towards y on a bumpy sphere, aoi choosing pigments, a clear slope { point_at } sphere
// over a tile shaded by slope with altitude (its shadow coloured by the slope where light passes)
#declare Ramp = color_map { [0 rgb <0.1, 0, 0.4>] [0.5 rgb <0, 0.8, 0.3>] [0.8 rgb <1, 0.9, 0>] [1 rgb <1, 0.1, 0>] }
box { <-0.95, -0.95, 0.5>, <0.95, 0.95, 1> pigment { rgb 0.7 } finish { Flat } translate <4, 2, 0> }
sphere { 0, 0.85 pigment { slope y color_map { Ramp } } normal { bumps 0.5 scale 0.15 } translate <4, 2, 0> }
box { <-0.95, -0.95, 0.5>, <0.95, 0.95, 1> pigment { rgb 0.7 } finish { Flat } translate <4, 0, 0> }
sphere { 0, 0.85 pigment { aoi pigment_map { [0.55 rgb <0.1, 0.1, 0.5>] [0.8 slope { <1, 1, 0>, 0.2, 0.9 } color_map { Ramp }]
                                             [1 rgb 1] } } finish { phong 0.5 } translate <4, 0, 0> }
box { <-0.95, -0.95, 0.5>, <0.95, 0.95, 1>
  pigment { slope { z, 0, 1 altitude y, -3, -1 } color_map { Ramp } } finish { Flat } translate <4, -2, 0> }
sphere { 0, 0.7 pigment { slope { point_at <6, 3, -8> } color_map { [0 rgbf <1, 0.2, 0, 0.9>] [1 rgbt <0.2, 0.4, 1, 0.6>] } }
  translate <3.9, -1.9, 0> }

// column 5: tilings (in the x-z plane: turned to face the camera)
Tile(5, 0, pigment { tiling 2 color_map { Bands } scale 0.3 rotate x * -90 })
Tile(5, 1, pigment { tiling 16 color_map { Bands } scale 0.3 rotate x * -90 })
Tile(5, 2, pigment { tiling 25 color_map { Bands } scale 0.3 rotate x * -90 })

// column 6: pavements (in the x-z plane too)
Tile(6, 0, pigment { pavement number_of_sides 3 number_of_tiles 6 pattern 5 form 1 interior 2 exterior 1
                     color_map { Bands } scale 0.25 rotate x * -90 })
Tile(6, 1, pigment { pavement number_of_sides 4 number_of_tiles 5 pattern 7 form 2 interior 1 exterior 2
                     color_map { Bands } scale 0.2 rotate x * -90 })
Tile(6, 2, pigment { pavement number_of_sides 6 number_of_tiles 4 pattern 3 form 2 interior 2
                     color_map { Bands } scale 0.15 rotate x * -90 })
