// light_group in a scene with photons, by POV-Ray 3.7's rules: only the global lights shoot
// photons, and at no plain target in a group without global_lights.  The glass sphere's caustic
// lands on the floor and on a group's box (every object collects photons, whatever lights it);
// the green glass sphere, in a group with global_lights, gets the global light's photons but
// not its own group's light's; the mirror cylinder and the blue glass sphere, in a group without
// global_lights, get none (the glass's shadow stays dark: photons would have brought its light).
// povc: fail-pct=99.0 warn-pct=99.0 reason="POV-Ray's photon map here depends on the order its threads shoot: four of its own renders at 80x60 came in two versions 0.75% of pixels apart (up to 12/255), its +WT1 render is one of them and povc draws the other exactly (0 pixels beyond 2/255); which order POV-Ray's one thread keeps is not found yet"
#version 3.7;
global_settings { assumed_gamma 1.0 photons { spacing 0.035 radius 0.25 } }
camera { location <0, 3.2, -5> look_at <0, 0.4, 0> angle 48 }
light_source { <3, 7, -2> color rgb 1.1 }
plane { y, 0 pigment { color rgb <0.9, 0.85, 0.8> } finish { diffuse 0.8 ambient 0.05 } }
sphere { <-0.6, 0.8, 0>, 0.8
  pigment { color rgbf <1, 0.8, 0.5, 0.9> }
  finish { ambient 0 diffuse 0 phong 0.8 }
  interior { ior 1.45 }
  photons { target refraction on reflection off }
}
light_group {
  light_source { <-3, 4, -3> color rgb <0.5, 0.6, 1> }
  box { <-1.8, 0, -1.6>, <-0.2, 0.15, -0.9> pigment { color rgb 0.9 } finish { diffuse 0.8 } }
  sphere { <-2.2, 0.5, 1.2>, 0.5
    pigment { color rgbf <0.6, 1, 0.6, 0.9> } finish { ambient 0 diffuse 0 phong 0.8 }
    interior { ior 1.5 } photons { target refraction on reflection off } }
  global_lights on
}
light_group {
  light_source { <2, 5, -4> color rgb 0.3 }
  cylinder { <1.2, 0, 0.6>, <1.2, 1.2, 0.6>, 0.35
    pigment { color rgb <0.8, 0.85, 0.9> } finish { ambient 0 diffuse 0.1 reflection 0.8 }
    photons { target reflection on } }
  sphere { <1.5, 0.4, -1.2>, 0.4
    pigment { color rgbf <0.6, 0.7, 1, 0.9> } finish { ambient 0 diffuse 0 phong 0.8 }
    interior { ior 1.5 } photons { target refraction on reflection off } }
}
