// A dense caustic gathered as POV-Ray gathers it: a glass sphere and a glass cylinder focus a
// point light onto the floor with photons close together and few of them gathered (gather 15, 30),
// so that nearly every gather fills its heap and overflows it.  POV-Ray's search walks its
// kd-tree keeping the first photon found past a full heap even when it is farther than the ones
// kept, and never enters the wrong side of an unsorted two-photon range: its radius there is not
// the exact nearest photons' (tracer/photons/kd_search.py walks it the same way).
#version 3.7;
global_settings { assumed_gamma 1.0 photons { spacing 0.015 gather 15, 30 radius 0.1 } }
camera { location <0, 4.5, -6> look_at <0, 0.3, 0> angle 38 }
light_source { <3, 7, 2> color rgb 1.2 }
plane { y, 0 pigment { color rgb <0.9, 0.85, 0.8> } finish { diffuse 0.8 ambient 0.1 } }
sphere { <-0.9, 0.8, 0>, 0.75
  pigment { color rgbf <1, 0.95, 0.85, 0.95> }
  finish { ambient 0 diffuse 0 phong 0.6 }
  interior { ior 1.5 }
  photons { target refraction on reflection off } }
cylinder { <1.0, 0.02, -0.3>, <1.0, 1.2, -0.3>, 0.5
  pigment { color rgbf <0.85, 0.95, 1, 0.95> }
  finish { ambient 0 diffuse 0 }
  interior { ior 1.4 }
  photons { target refraction on reflection off } }
