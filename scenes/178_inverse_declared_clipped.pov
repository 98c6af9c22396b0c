// object { ClippedDeclared inverse } and the objects a camera ray starts in (POV-Ray 3.7): the
// camera is inside an object only where it is inside the object's box and inside the object with
// its own clipped_by left out (tracepixel.cpp InitRayContainerState tests Inside, not
// Inside_Object), for a declared object placed by object { } as for one written out.  The camera
// stands inside the big sphere's box, inside the sphere and outside its clipping box, looking out
// through the clipped-away side: inside the inverted object with its clip, outside it without, so
// the fog reaches the camera (povc tested the placed copy with its clips: no fog, 0% before).
// POV-Ray's object { S inverse } is its copy of S inverted, clips as they are (inside: outside the
// sphere, inside the clip), as S written out with inverse: the difference (right) and intersection
// (left) show their sides beyond the clip (povc inverted the clipped whole before).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 1, 1.2> look_at <0, 0.2, 8> angle 70 }
light_source { <-4, 9, -5> color rgb 1 }
background { rgb <0.3, 0.4, 0.5> }
fog { distance 6 color rgbf <0.7, 0.7, 0.8, 0.1> }
plane { y, -1 pigment { checker rgb 0.8 rgb 0.4 } }
#declare S = sphere { 0, 2 pigment { rgb <1, 0.5, 0.2> } clipped_by { box { <-3, -3, -3>, <3, 3, 0.3> } } }
object { S inverse }
sphere { <-1.2, 0, 4.5>, 0.6 pigment { rgb <0.3, 0.8, 0.3> } }
sphere { <1.4, 0.2, 5>, 0.6 pigment { rgb <0.3, 0.5, 1> } }
difference {
  box { <-1, -1, -1>, <1, 1, 1> pigment { rgb <0.9, 0.9, 0.3> } }
  object { S inverse scale 0.5 }
  rotate y * 150
  translate <2.5, 0, 9>
}
intersection {
  box { <-1, -1, -1>, <1, 1, 1> pigment { rgb <0.4, 0.9, 0.9> } }
  object { S inverse scale 0.6 }
  rotate y * 140
  translate <-2.8, 0, 8>
}
