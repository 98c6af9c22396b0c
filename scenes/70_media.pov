// Participating media in hollow objects (POV-Ray 3.7's default method 3, no jitter): a box of
// absorbing media, a sphere of emitting media shaped by a spherical density, a box of
// scattering media lit by a spotlight (its beam and the shadow of a sphere inside it), and a
// cylinder of media whose density follows a gradient pattern through a density_map.
// (max_trace_level 10: with 5, rays through the sphere then the box stop black in povc but
// not in POV-Ray, a difference that has nothing to do with media.)
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0, 1.2, -7> look_at <0, 0.2, 0> angle 60 }

light_source { <-2.5, 6, -2> color rgb 1.2 spotlight point_at <1.4, -1, 0.4> radius 9 falloff 15 }
light_source { <5, 5, -8> color rgb 0.35 }

plane { y, -1.05 pigment { checker rgb 0.85 rgb <0.35, 0.4, 0.7> } }
plane { -z, -4 pigment { rgb <0.6, 0.55, 0.5> } }

box { <-3.3, -0.9, -0.6>, <-1.7, 0.9, 1.1> rotate y * 20
  pigment { rgbt 1 } hollow
  interior { media { absorption <0.15, 0.6, 0.9> } } }

sphere { 0, 1 pigment { rgbt 1 } hollow
  interior { media { emission <1.2, 0.6, 0.2>
    density { spherical color_map { [0 rgb 0] [0.6 rgb 0.8] [1 rgb 1.5] } } } }
  scale 0.7 translate <-0.3, 0.1, -1.6> }

box { <0.35, -0.95, -0.6>, <2.9, 1.6, 1.5>
  pigment { rgbt 1 } hollow
  interior { media { scattering { 1, 0.35 } intervals 2 } } }
sphere { <1.5, 0.2, 0.5>, 0.3 pigment { rgb <0.9, 0.25, 0.2> } }

cylinder { <-1.1, -0.9, 3.0>, <-1.1, 2.2, 3.0>, 0.7
  pigment { rgbt 1 } hollow
  interior { media { absorption 1.1 emission <0.1, 0.3, 0.6>
    density { gradient y scale 3.1 translate -0.9 * y density_map { [0 rgb 1] [1 rgb 0.1] } } } } }
