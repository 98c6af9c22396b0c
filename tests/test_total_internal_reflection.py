"""Total internal reflection, as POV-Ray 3.7 traces it: the light that cannot leave the glass is
mirrored back, unfiltered, and the surface's own mirror (``reflection``) at that normal is then
skipped, since the totally reflected ray is the one traced in its place.  A flattened glass
ellipsoid seen from above reflects totally near its rim: povc added the surface's mirror there too
(83.8% of pixels within 2/255 of POV-Ray; textures.inc's glasses in portfolio/m_textures 79%)."""
import numpy as np
import pytest

from compare.metrics import difference_metrics
from sdl import load_scene
from tracer import paths
from tracer.prepared_scene import PreparedScene

GLASS = """#version 3.7;
global_settings { assumed_gamma 1.0 %s }
camera { right x*image_width/image_height location <0, 4, 0.01> look_at 0 angle 35 }
light_source { <-500, 300, -500> rgb 1 }
light_source { <500, 500, 500> rgb 0.7 shadowless }
plane { y, -1 pigment { checker rgb 1 rgb <0, 0, 1> rotate <0, 45, 0> scale 0.25 } finish { ambient 1 } }
sphere { 0, 1 scale <1, 0.4, 1>
  texture { %s pigment { rgbf <0.7, 0.5, 0.1, 0.6> } finish { ambient 0.1 diffuse 0.1 reflection 0.25 specular 1 roughness 0.001 } }
  interior { ior 1.5 } }
"""
# a layered texture sends the scene to the numpy stages (``integrator.shade_entries``)
LAYER_BELOW = "pigment { rgbf <1, 1, 1, 1> } } texture {"


@pytest.mark.parametrize("path", ["kernels", "numpy"])
@pytest.mark.parametrize("max_trace_level", [5, 12])
def test_a_totally_reflected_ray_replaces_the_surfaces_mirror(render_both, tmp_path, path, max_trace_level):
    scene = tmp_path / f"tir_{path}.pov"
    scene.write_text(GLASS % (f"max_trace_level {max_trace_level}", LAYER_BELOW if path == "numpy" else ""))
    assert paths.supports(PreparedScene(load_scene(scene, width=16, height=12))) == (path == "kernels")
    reference, ours = render_both(scene, 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
