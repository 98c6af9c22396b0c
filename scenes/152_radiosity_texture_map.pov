// povc: options="+WT1" reason="radiosity: POV-Ray's one-thread render is repeatable, its threads' order is not"
// Radiosity over a texture made of textures (an object pattern): POV-Ray shades hit
// after hit, and each hit sees the radiosity samples the hits before it filed. povc shaded all the
// hits of a map's textures before the plain ones, so its cache filled in another order and its
// picture differed from POV-Ray's one-thread render (advanced/object_pattern: 91.2% -> 100%
// with its metal's mirror taken out).
#version 3.7;
global_settings { assumed_gamma 1.0
    radiosity { pretrace_start 0.08 pretrace_end 0.02 count 50 nearest_count 5 error_bound 0.15
                recursion_limit 1 low_error_factor 0.5 gray_threshold 0 minimum_reuse 0.015 } }
camera { location <5, 3, 6> look_at <0, 0.6, 0> angle 40 }
light_source { <-3, 10, 18> color rgb <1, 0.9, 0.8> * 2 }
sphere { 0, 1 texture { pigment { gradient y color_map { [0 rgb 1] [0.3 rgb <0.6, 0.7, 1>] } }
         finish { diffuse 0 ambient 1 } } hollow no_shadow scale 1000 }
plane { y, 0 texture { pigment { rgb 0.6 } finish { ambient 0 diffuse 0.6 } } }
#declare Plain = texture { pigment { rgb 0.6 } finish { ambient 0 diffuse 0.6 } }
#declare Red = texture { pigment { rgb <0.7, 0.2, 0.1> } finish { ambient 0 diffuse 0.5 } }
cylinder { 0, 2*y, 0.4
    texture { object { box { <-1, 0.6, -1>, <1, 1.2, 1> } texture { Plain }, texture { Red } } } }
sphere { <-0.8, 0.5, 1.2>, 0.5 texture { Plain } }
