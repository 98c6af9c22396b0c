// povc: options="+WT1" reason="subsurface light's numbers are handed out in the order one render thread shades"
// Subsurface light transport: a wax sphere lit from above-left and a marble-like box beside it, on a
// plain floor.  Their diffuse light is POV-Ray 3.7's dipole BSSRDF (Halton sample directions, the
// reduced albedo from pigment x diffuse), plus single scattering and highlights.
#version 3.7;
global_settings { assumed_gamma 1.0 mm_per_unit 20 subsurface { samples 60, 12 } }
camera { location <0, 1.6, -4.2> look_at <0, 0.6, 0> angle 40 }
light_source { <-4, 6, -3> color rgb 1.2 }
plane { y, 0 pigment { color rgb <0.55, 0.6, 0.7> } finish { diffuse 0.7 ambient 0.05 } }
sphere { <-0.6, 0.7, 0>, 0.7
  pigment { color rgb <0.9, 0.6, 0.2> }
  finish { diffuse 0.7 specular 0.4 roughness 0.05 subsurface { translucency <2.0, 1.0, 0.4> } }
  interior { ior 1.45 }
}
box { <0.3, 0, -0.4>, <1.2, 0.9, 0.5>
  pigment { color rgb <0.85, 0.82, 0.78> }
  finish { diffuse 0.8 subsurface { translucency 0.6 } }
  interior { ior 1.5 }
  rotate y*-20
}
