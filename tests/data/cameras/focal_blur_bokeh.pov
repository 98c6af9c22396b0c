// Focal blur through a bokeh pigment: aperture points drawn where the pigment is light (a ring).
#include "_scene.inc"
camera { location <0, 1, -6> look_at <0, 0.5, 2> angle 60 aperture 1.2 blur_samples 30 focal_point <0, 0, 3>
         bokeh { pigment { onion color_map { [0 rgb 0] [0.3 rgb 0] [0.35 rgb 1] [0.5 rgb 1] [0.55 rgb 0] }
                           translate <0.5, 0.5, 0> } } }
