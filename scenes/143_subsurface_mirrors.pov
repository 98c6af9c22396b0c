// povc: options="+WT1" reason="subsurface light's numbers are handed out in the order one render thread shades"
// Subsurface light seen in mirrors: a translucent floor that reflects (Fresnel), a wax sphere on it and
// a chrome sphere showing both.  POV-Ray draws each shading's sample directions and depths in the
// depth-first order of each pixel's ray tree (the reflected rays' shadings right after their
// pixel's own): povc traces each 32-pixel block twice to hand them out in that order.
#version 3.7;
global_settings { assumed_gamma 1.0 mm_per_unit 25 subsurface { samples 40, 8 } }
camera { location <0, 1.4, -4> look_at <0, 0.5, 0> angle 45 }
light_source { <-3, 5, -4> color rgb 1.1 }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.7, 0.8, 1>] [1 rgb <0.1, 0.2, 0.7>] } } }
plane { y, 0
  pigment { checker color rgb <0.85, 0.8, 0.75> color rgb <0.3, 0.28, 0.25> scale 0.5 }
  finish { diffuse 0.8 specular 0.4 reflection { 0.25 fresnel } conserve_energy subsurface { translucency 0.5 } }
  interior { ior 1.5 }
}
sphere { <-0.5, 0.6, 0>, 0.6
  pigment { color rgb <0.9, 0.4, 0.3> }
  finish { diffuse 0.7 specular 0.5 roughness 0.04 subsurface { translucency <1.5, 0.6, 0.4> } }
  interior { ior 1.4 }
}
sphere { <0.8, 0.5, 0.4>, 0.5
  pigment { color rgb 1 }
  finish { ambient 0 diffuse 0 specular 0.7 roughness 0.01 reflection { 0.7 metallic } }
}
