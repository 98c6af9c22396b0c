// cutaway_textures with interior_texture (POV-Ray 3.7): an interior_texture works on a cutaway
// object's textured members as anywhere (the back of their surface shows it), but a cut face of an
// untextured member shows only the textures of the members holding the point, never their
// interior_textures (Determine_Textures takes a member's Texture).  Left: a bowl (a sphere clipped
// at y = 0.3, checkered, red inside) intersected with an untextured box: the box's cut face shows
// the checker.  Middle: the same bowl, blue and yellow inside, minus an untextured box.  Right: the
// texture and interior_texture given to the cutaway intersection itself go to all its members.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -7> look_at <0, -0.2, 0> angle 52 }
light_source { <-6, 10, -8> color rgb 1 }
light_source { <8, 6, -4> color rgb 0.4 }
background { color rgb <0.3, 0.35, 0.45> }
plane { y, -1.2 pigment { rgb 0.55 } }

intersection {
  sphere { 0, 1
    texture { pigment { checker rgb <1, 0.8, 0.2>, rgb <0.2, 0.6, 0.2> scale 0.35 } finish { phong 0.4 } }
    interior_texture { pigment { rgb <0.9, 0.1, 0.1> } }
    clipped_by { plane { y, 0.3 } } }
  box { <-1.5, -1.5, -0.4>, <1.5, 1.5, 1.5> }
  cutaway_textures
  rotate y * 20
  translate <-2.4, 0, 0>
}
difference {
  sphere { 0, 1
    texture { pigment { rgb <0.2, 0.4, 1> } }
    interior_texture { pigment { rgb <1, 0.9, 0.2> } }
    clipped_by { plane { y, 0.3 } } }
  box { <0, -2, -2>, <2, 0, 0> }
  cutaway_textures
  rotate y * -30
}
intersection {
  sphere { 0, 1 clipped_by { plane { y, 0.3 } } }
  box { <-1.5, -1.5, -0.4>, <1.5, 1.5, 1.5> }
  texture { pigment { rgb <0.2, 0.9, 0.4> } }
  interior_texture { pigment { rgb <0.9, 0.3, 0.9> } }
  cutaway_textures
  rotate y * -20
  translate <2.4, 0, 0>
}
