// light_group with media: POV-Ray lights the media a ray crosses by the lights of the object the
// ray ends on.  In a box of scattering media, rays ending on the left sphere (its group's red
// light only, global_lights off) see the media lit red, those ending on the right sphere (a blue
// light and the global ones) lit white and blue, the rest lit by the global light alone; a
// shadowless light in a group lights no media (POV-Ray's fill lights never do).
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0, 1.5, -6> look_at <0, 0.5, 0> angle 55 }

light_source { <-3, 6, -4> color rgb 0.9 }
plane { y, -1 pigment { checker rgb 0.8 rgb <0.35, 0.4, 0.6> } }

box { <-2.6, -0.9, -1.2>, <2.6, 2, 1.5>
  pigment { rgbt 1 } hollow
  interior { media { scattering { 1, 0.7 } absorption 0.1 } } }

light_group {
  light_source { <-1, 3, -2> color rgb <2.5, 0.5, 0.3> }
  sphere { <-1.3, 0.4, 0.3>, 0.65 pigment { rgb 0.9 } }
  global_lights off
}
light_group {
  light_source { <2, 3, -2> color rgb <0.3, 0.6, 2.5> }
  sphere { <1.3, 0.4, 0.3>, 0.65 pigment { rgb <1, 0.9, 0.7> } }
  global_lights on
}
light_group {
  light_source { <0, 3, -3> color rgb <0.6, 0.6, 0.1> shadowless }
  box { <-0.3, -0.9, 0.6>, <0.3, 1.2, 1.2> pigment { rgb 0.7 } }
  global_lights on
}
