// Photons from every point of an area light (light_source { photons { area_light } }): each
// direction POV-Ray draws is shot from each of the grid's 4 x 3 points, aimed at the target from
// there, each with a twelfth of the light, the spacing widened by sqrt(12); the glass sphere's
// caustic is the sum of twelve caustics, a soft one (a spotlight, so each photon's share also
// follows the cone from where it leaves).
#version 3.7;
global_settings { assumed_gamma 1.0 photons { spacing 0.03 radius 0.3 } }
camera { location <0, 5, -7> look_at <0, 0.4, 0> angle 40 }
light_source { <3, 7, 3> color rgb 1.1
  spotlight point_at <0, 0, 0> radius 20 falloff 30
  area_light <1.6, 0, 0>, <0, 0, 1.2>, 4, 3
  photons { area_light } }
plane { y, 0 pigment { color rgb <0.9, 0.85, 0.8> } finish { diffuse 0.8 ambient 0.1 } }
sphere { <0, 1, 0>, 0.9
  pigment { color rgbf <1, 0.95, 0.8, 0.95> }
  finish { ambient 0 diffuse 0 phong 0.8 }
  interior { ior 1.5 }
  photons { target refraction on reflection off } }
