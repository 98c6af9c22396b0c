// bounded_by only culls rays: an object is seen by the rays that meet its bounding solids
// (ahead of them, or from inside), all of it where it is seen.  A bound that encloses its
// object changes nothing; one that does not shows the object through the bound's silhouette.
// (POV-Ray's shadows of such an object depend on its shadow cache, that is on the order the
// pixels are traced in; those objects cast no shadow here.)
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"

camera { location <0, 4, -11> look_at <0, 0.6, 0> angle 50 }
light_source { <-10, 20, -15> color White }
background { color rgb <0.1, 0.1, 0.15> }
plane { y, -1 pigment { checker color rgb 0.9 color rgb 0.5 } finish { reflection 0.15 } }

// enclosing bound: as if there were none
sphere { <-3.2, 0.5, 0>, 1.5 bounded_by { box { <-5, -1.1, -1.6>, <-1.6, 2.1, 1.6> } }
  pigment { Red } finish { phong 0.6 } }

// a bound smaller than its object: the sphere is seen through a slab
sphere { <0, 0.5, 0>, 1.5 bounded_by { box { <-2, 0, -2>, <2, 1, 2> } } no_shadow
  pigment { Green } finish { phong 0.6 } }

// bounded by two solids (both must be met), after a transform (which moves the bound too)
sphere { 0, 1.5
  bounded_by { sphere { <0.8, 0, 0>, 1.2 } sphere { <-0.8, 0, 0>, 1.2 } }
  pigment { Blue } finish { phong 0.6 } no_shadow
  rotate 30*y translate <3.2, 0.5, 0> }

// a union bounded_by a cylinder, and clipped_by { bounded_by }
union {
  box { <-0.6, -1, -0.6>, <0.6, 0.2, 0.6> }
  sphere { <0, 0.4, 0>, 0.6 }
  bounded_by { cylinder { <0, -2, 0>, <0, 2, 0>, 0.55 } }
  clipped_by { bounded_by }
  pigment { Orange }
  translate <-1.5, 0, -3> }
