// Photons from a parallel light: POV-Ray shoots them along the light's direction from its plane,
// on rings of radius (not angle) around the point facing the target's bounding sphere, spaced by
// the spacing itself (no distance divides it), and stores them without the distance squared; a
// glass sphere focuses the parallel light into a tight caustic on the floor.
#version 3.7;
global_settings { assumed_gamma 1.0 photons { spacing 0.03 radius 0.2 } }
camera { location <0, 5, -7> look_at <0, 0.4, 0> angle 40 }
light_source { <5, 6, 4> color rgb 1 parallel point_at <0, 0, 0> }
plane { y, 0 pigment { color rgb <0.9, 0.85, 0.8> } finish { diffuse 0.8 ambient 0.1 } }
sphere { <0, 1, 0>, 0.9
  pigment { color rgbf <1, 0.95, 0.8, 0.95> }
  finish { ambient 0 diffuse 0 phong 0.8 }
  interior { ior 1.5 }
  photons { target refraction on reflection off } }
