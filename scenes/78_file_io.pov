// File I/O round trip: a ring of beads is written to a data file (#fopen write, #write of
// floats, vectors and strings), the file is read back item by item (#read in a
// #while (defined(F)) loop until the end of the file undefines F), and each bead is placed
// where the file says, in the colour the file names; a label counts the beads read.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -9> look_at <0, 0.3, 0> angle 45 }
light_source { <-5, 9, -6> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.3 shadowless }
plane { y, -1 pigment { checker color rgb 0.8 color rgb 0.6 } finish { ambient 0.1 } }

#declare Names = array[3] { "red", "green", "blue" }
#declare Colours = array[3] { rgb <0.9, 0.2, 0.1>, rgb <0.2, 0.8, 0.2>, rgb <0.2, 0.3, 0.95> }
#fopen Out "78_file_io.data" write
#for (I, 0, 17)
  #declare A = radians(I * 20);
  #write (Out, "\"", Names[mod(I, 3)], "\", ", <3 * cos(A), 0.4 * sin(3 * A), 3 * sin(A)>, ",", 0.15 + 0.02 * I, ",\n")
#end
#fclose Out

#declare Count = 0;
#fopen In "78_file_io.data" read
#while (defined(In))
  #read (In, Name, Place, Radius)
  #if (defined(In))
    #declare Count = Count + 1;
    #declare K = (strcmp(Name, "red") = 0 ? 0 : (strcmp(Name, "green") = 0 ? 1 : 2));
    sphere { Place, Radius pigment { color Colours[K] } finish { phong 0.5 } }
  #end
#end

#fopen Log "78_file_io.data" append
#write (Log, "\"count\", ", Count, "\n")
#fclose Log
#fopen Again "78_file_io.data" read
#while (defined(Again)) #read (Again, Last) #end
// the last value read is the count appended: a box as tall as the count in tenths
box { <-0.3, -1, -0.3>, <0.3, -1 + Last / 10, 0.3> pigment { color rgb <1, 0.8, 0.3> } }
