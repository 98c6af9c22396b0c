// text { ttf ... }: TrueType glyphs extruded along z, in several fonts (POV-Ray's timrom,
// cyrvetic, crystal and the internal povlogo), kerned ("AV", "Wa"), spaced by an offset
// vector, rotated, and cut by CSG (a text subtracted from a box).
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 2.2, -7> look_at <0, 0.6, 0> angle 52 }
light_source { <-8, 12, -14> color rgb 1 }
light_source { <10, 6, -6> color rgb 0.35 }
background { color rgb <0.08, 0.1, 0.14> }
plane { y, -1 pigment { checker color rgb 0.8 color rgb 0.45 } }

#declare Gold = texture { pigment { color rgb <1, 0.75, 0.25> } finish { phong 0.6 phong_size 30 ambient 0.12 diffuse 0.75 } }

// timrom with kerning pairs, standing on the floor
text { ttf "timrom.ttf" "AVWay" 0.25, 0 texture { Gold } scale 1.1 translate <-3.4, -1, 0> }

// cyrvetic spaced by an offset vector (x and y), turned about y
text { ttf "cyrvetic.ttf" "Sans" 0.4, <0.1, 0.05, 0>
  pigment { color rgb <0.3, 0.6, 1> } finish { phong 0.4 ambient 0.12 }
  rotate <0, -35, 0> translate <0.6, -1, -0.5> }

// crystal, leaning back, thick
text { ttf "crystal.ttf" "povc" 0.6, 0
  pigment { color rgb <0.5, 0.9, 0.4> } finish { ambient 0.12 }
  rotate <-25, 0, 0> translate <-2.6, 1.3, 1.5> }

// a box with a word cut through it (CSG), and the internal POV-Ray logo font
difference {
  box { <0, -0.3, -0.1>, <2.3, 0.9, 0.3> }
  text { ttf "timrom.ttf" "Cut" 0.6, 0 translate <0.15, -0.1, -0.2> }
  pigment { color rgb <0.9, 0.3, 0.25> } finish { phong 0.3 ambient 0.12 }
  rotate <0, 20, 0> translate <0.9, 1.2, 1.2>
}
text { internal 4 "a" 0.3, 0 pigment { color rgb <1, 0.9, 0.8> } scale 0.9 translate <2.4, -1, -1.2> }
