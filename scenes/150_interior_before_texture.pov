// povc: warn-pct=99.5 reason="the glass julia fractal: 4 pixels where rays cross it a third time differ (99.917% at 80x60, 99.948% at 160x120; at max_trace_level 2 the julia alone is 100%, at 3 99.92%), as in objects/fractal2 (99.75%)"
// An interior written before the texture stays the object's (POV-Ray keeps both): a julia
// fractal, an isosurface, a height field and a blob of glass, each `interior { ior ... }` then
// `texture { ... }`. povc used to apply these shapes' modifiers one call at a time, so the
// texture that came after dropped the interior and the glass did not bend light (objects/fractal2).
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 3 }
camera { location <0, 1.2, -5> look_at <0, 0.2, 0> angle 50 }
light_source { <4, 6, -5> color rgb 1 }
plane { y, -1 pigment { checker color rgb 0.9 color rgb 0.2 scale 0.5 } }
plane { z, 3 pigment { checker color rgb <1, 0.5, 0.3> color rgb <0.2, 0.3, 0.8> scale 0.4 } }
julia_fractal {
    <0.02, -0.02, 0.8, 0> quaternion sqr max_iteration 8 precision 20
    interior { ior 1.5 }
    texture { pigment { rgbf <0.9, 0.5, 0.4, 0.9> } finish { phong 0.3 } }
    rotate <40, -30, 120> translate <-1.3, 0.5, 0>
}
isosurface {
    function { x*x + y*y*1.5 + z*z - 0.5 } contained_by { box { -1, 1 } } max_gradient 4
    interior { ior 1.6 }
    texture { pigment { rgbf <0.8, 1, 0.8, 0.9> } }
    translate <1.3, 0.4, 0>
}
height_field {
    function 24, 24 { 0.3 + 0.4*sin(x*pi)*sin(y*pi) }
    interior { ior 1.4 }
    texture { pigment { rgbf <0.8, 0.8, 1, 0.9> } }
    translate <-0.5, -1, -0.5> scale <1.4, 1, 1> translate <0, 0, -1.2>
}
blob {
    threshold 0.5
    sphere { <-0.3, 0, 0>, 0.6, 1 } sphere { <0.3, 0, 0>, 0.6, 1 }
    interior { ior 1.3 }
    texture { pigment { rgbf <1, 0.9, 0.7, 0.9> } }
    translate <0.2, 1.4, 0.5>
}
