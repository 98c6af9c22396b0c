// trace(), inside(), min_extent/max_extent and material: pins stood on a hilly ground where
// trace() meets it, each along the normal trace() hands back; inside() colours them by whether
// they stand inside a declared region; a glass ball and a wooden block take declared materials.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -9> look_at <0, 0.4, 0> angle 50 }
light_source { <-5, 9, -6> color rgb 1 }
light_source { <6, 5, -3> color rgb 0.35 shadowless }

#declare Ground = union {
  difference {
    box { <-5, -1, -4>, <5, 0, 4> }
    cylinder { <1.5, -2, 1>, <1.5, 1, 1>, 1.2 }
  }
  sphere { <-1.5, -1.2, 0.5>, 2 }
  torus { 1.1, 0.35 translate <1.5, -0.1, 1> }
}
object { Ground pigment { color rgb <0.75, 0.7, 0.6> } finish { diffuse 0.8 ambient 0.05 } }

#declare Region = sphere { <-1, 0, 0>, 2.2 scale <1.4, 1, 1> }
#declare Normal = <0, 0, 0>;
#declare Lo = min_extent(Ground);
#declare Hi = max_extent(Ground);
#declare I = 0;
#while (I < 9)
  #declare J = 0;
  #while (J < 6)
    #declare Start = <-4 + I, Hi.y + 3, -2.5 + J * 0.9 + 0.2 * I>;
    #declare Foot = trace(Ground, Start, -y, Normal);
    #if (vlength(Normal) > 0)
      union {
        cylinder { Foot, Foot + Normal * 0.55, 0.05 }
        sphere { Foot + Normal * 0.6, 0.12 }
        #if (inside(Region, Foot - Normal * 0.01))
          pigment { color rgb <0.9, 0.25, 0.15> }
        #else
          pigment { color rgb <0.2, 0.45, 0.9> }
        #end
        finish { phong 0.4 }
      }
    #end
    #declare J = J + 1;
  #end
  #declare I = I + 1;
#end

#declare Glass = material {
  texture { pigment { color rgbf <0.9, 1, 0.95, 0.85> } finish { ambient 0 diffuse 0.1 phong 0.8 } }
  interior { ior 1.5 }
}
#declare Striped = material {
  texture { pigment { gradient x color_map { [0 color rgb <0.6, 0.35, 0.15>] [0.5 color rgb <0.9, 0.7, 0.4>] [1 color rgb <0.6, 0.35, 0.15>] } } }
  scale 0.4
}
// a ball dropped onto the ground from above the hill, and a block on the far edge of the box
#declare Drop = trace(Ground, <-1.5, 10, -1.2>, -y);
sphere { Drop + y * 0.7, 0.7 material { Glass } }
box { <-0.5, 0, -0.5>, <0.5, 0.8, 0.5> material { Striped rotate y * 30 } translate <Hi.x - 1.2, 0, Lo.z + 5.5> }
