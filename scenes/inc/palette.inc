// A small local include: a macro returning a colour and a declared finish.
#macro Pale(C) (C * 0.5 + White * 0.5) #end
#declare Shiny = finish { phong 0.8 phong_size 60 }
