// Height fields from every image type POV-Ray 3.7 reads for them (images in scenes/hf_formats,
// written by make_images.py there): 8- and 16-bit pgm, ppm, tga (colour, grey, palette), bmp
// (colour, palette), jpeg (colour, grey), tiff (8-bit colour, 16-bit grey), png (16-bit grey,
// 16-bit colour, 8-bit colour, palette), hdr and exr; half of them by file type keyword, the
// others by extension; smooth ones alternate with faceted ones, one has a water_level.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <4.6, 9.5, -4.2> look_at <4.6, 0, 3.1> angle 58 }
light_source { <-4, 12, -6> color rgb 1 }
light_source { <12, 6, -2> color rgb 0.3 }
plane { y, -0.01 pigment { color rgb 0.35 } }
#declare Heights = texture {
  pigment { gradient y color_map { [0 rgb <0.1, 0.2, 0.9>] [0.35 rgb <0.1, 0.8, 0.3>] [0.6 rgb <0.9, 0.8, 0.2>]
                                   [0.8 rgb <0.8, 0.3, 0.1>] [1 rgb 1] } }
  finish { phong 0.3 }
}
height_field { pgm "hf_formats/g8.pgm" smooth texture { Heights } scale <1.7, 0.9, 1.3> translate <0.0, 0, 5.4> }  // g8.pgm
height_field { "hf_formats/g16.pgm" texture { Heights } scale <1.7, 0.9, 1.3> translate <1.9, 0, 5.4> }  // g16.pgm
height_field { ppm "hf_formats/c8.ppm" smooth texture { Heights } scale <1.7, 0.9, 1.3> translate <3.8, 0, 5.4> }  // c8.ppm
height_field { "hf_formats/c16.ppm" smooth texture { Heights } scale <1.7, 0.9, 1.3> translate <5.7, 0, 5.4> }  // c16.ppm
height_field { tga "hf_formats/c8.tga" texture { Heights } scale <1.7, 0.9, 1.3> translate <7.6, 0, 5.4> }  // c8.tga
height_field { "hf_formats/g8.tga" smooth texture { Heights } scale <1.7, 0.9, 1.3> translate <0.0, 0, 3.6> }  // g8.tga
height_field { tga "hf_formats/p.tga" smooth texture { Heights } scale <1.7, 0.9, 1.3> translate <1.9, 0, 3.6> }  // p.tga
height_field { "hf_formats/c8.bmp" water_level 0.3 texture { Heights } scale <1.7, 0.9, 1.3> translate <3.8, 0, 3.6> }  // c8.bmp
height_field { bmp "hf_formats/p.bmp" smooth texture { Heights } scale <1.7, 0.9, 1.3> translate <5.7, 0, 3.6> }  // p.bmp
height_field { "hf_formats/c8.jpg" smooth texture { Heights } scale <1.7, 0.9, 1.3> translate <7.6, 0, 3.6> }  // c8.jpg
height_field { jpeg "hf_formats/g8.jpg" texture { Heights } scale <1.7, 0.9, 1.3> translate <0.0, 0, 1.8> }  // g8.jpg
height_field { "hf_formats/c8.tif" smooth texture { Heights } scale <1.7, 0.9, 1.3> translate <1.9, 0, 1.8> }  // c8.tif
height_field { tiff "hf_formats/g16.tif" smooth texture { Heights } scale <1.7, 0.9, 1.3> translate <3.8, 0, 1.8> }  // g16.tif
height_field { "hf_formats/g16.png" texture { Heights } scale <1.7, 0.9, 1.3> translate <5.7, 0, 1.8> }  // g16.png
height_field { png "hf_formats/c16.png" smooth texture { Heights } scale <1.7, 0.9, 1.3> translate <7.6, 0, 1.8> }  // c16.png
height_field { "hf_formats/c8.png" smooth texture { Heights } scale <1.7, 0.9, 1.3> translate <0.0, 0, 0.0> }  // c8.png
height_field { png "hf_formats/p.png" texture { Heights } scale <1.7, 0.9, 1.3> translate <1.9, 0, 0.0> }  // p.png
height_field { "hf_formats/f.hdr" smooth texture { Heights } scale <1.7, 0.9, 1.3> translate <3.8, 0, 0.0> }  // f.hdr
height_field { exr "hf_formats/f.exr" smooth texture { Heights } scale <1.7, 0.9, 1.3> translate <5.7, 0, 0.0> }  // f.exr
