// One declared object placed in two light groups and once outside them: each placement is lit by
// its own group's light (red, blue) and the plain one by the scene's light alone, as POV-Ray copies
// a declared object at every use. povc chose lights per texture id, which the placements shared,
// so every placement took the last group's light (advanced/abyss's mines).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5.5> look_at <0, -0.2, 0> }
light_source { <0, 10, -10> rgb 0.3 }
plane { y, -1.2 pigment { rgb 0.6 } }
#declare Thing = union {
    sphere { 0, 0.7 }
    box { <-0.45, -1.2, -0.45>, <0.45, -0.6, 0.45> }
    texture { pigment { rgb 1 } finish { phong 0.4 } }
}
light_group {
    object { Thing }
    light_source { <-10, 3, -10> rgb <1, 0.1, 0> }
    translate -x*1.7
    global_lights on
}
light_group {
    object { Thing rotate y*30 }
    light_source { <10, 3, -10> rgb <0, 0.2, 1> shadowless }
    global_lights off
}
object { Thing translate x*1.7 }
