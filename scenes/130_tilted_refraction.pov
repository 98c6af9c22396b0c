// Refraction about a strongly tilted normal: where the normal pattern turns the shading normal away
// from the ray, POV-Ray refracts about it turned back to face the ray (advanced/wineglass's wine).
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }
camera { location <0, 4, -6> look_at <0, 0, 0> angle 50 }
light_source { <10, 50, 35> color rgb 1 }
light_source { <-35, 30, -150> color rgb 1 }
plane { y, -1.5 pigment { checker rgb 0.2 rgb 0.8 } }
disc { <-0.9, 0, 0>, y, 1.9
  texture { pigment { rgbf <1, 0, 0, 0.85> } finish { reflection 0.05 specular 1 roughness 0.01 }
            normal { onion 0.9 frequency 3 sine_wave turbulence 0.15 scale 1.2 } }
  interior { ior 1.45 } }
sphere { <2, 0, 1>, 0.8
  texture { pigment { rgbf <0.8, 1, 0.9, 0.9> } normal { ripples 1.5 scale 0.3 } finish { phong 0.5 } }
  interior { ior 1.5 } }
