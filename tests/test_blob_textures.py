"""Textures of single blob components (tracer/blob_textures.py): weights by the components' fields.

The per-element densities are checked against the blob kernel's summed field (``field``, run as
plain Python); the weights' normalisation and adc_bailout cut, the inherited texture of untextured
components (a declared blob placed twice under one textured union) and the picture against POV-Ray
(scene 103_shapes_more, tests/test_scenes.py).
"""
import numpy as np

from sdl import load_scene
from tracer.blob_textures import BlobTextures, TexturedBlob, element_densities
from tracer.prepared_scene import PreparedScene
from tracer.scene import Texture, Finish
from tracer.patterns import Solid
from tracer.shapes.blob import CYLINDER_COMPONENT, SPHERE_COMPONENT, STRIDE, BlobComponent, field
from tracer.transform import IDENTITY

RNG = np.random.default_rng(5)


def _blob():
    parts = [BlobComponent(SPHERE_COMPONENT, 1.0, 1.0, centre=(0, 0, 0)),
             BlobComponent(SPHERE_COMPONENT, -0.7, 0.8, centre=(0.6, 0.1, 0)).transformed(np.diag([1.0, 1.5, 1, 1])),
             BlobComponent(CYLINDER_COMPONENT, 2.0, 0.5, base=(-1, -1, 0), apex=(1, 0.5, 0.5))]
    return TexturedBlob(parts, threshold=0.5)


def test_densities_add_up_to_the_kernels_field():
    blob = _blob()
    par = blob.parameter_row()
    numbers = np.asarray(blob.more_parameters()).reshape(-1, STRIDE)
    signs = np.array([np.sign(c.strength) for _, c in blob._elements])
    p = RNG.uniform(-1.0, 1.0, (600, 3))
    got = element_densities(numbers, p) @ signs
    want = np.array([field(par, 0, *q) for q in p])
    assert np.count_nonzero(want) > 100
    assert np.allclose(got, want, atol=1e-12)


def test_weights_are_normalised_and_cut_below_the_bailout():
    blob = _blob()
    red, blue = Texture(Solid((1, 0, 0)), Finish()), Texture(Solid((0, 0, 1)), Finish())
    textures = [red if c.strength > 0 else blue for _, c in blob._elements]
    composite = BlobTextures(blob.more_parameters(), textures, IDENTITY, 0.05)
    assert len(composite.entries) == 2            # one entry per distinct texture
    p = RNG.uniform(-1.2, 1.2, (300, 3))
    w = composite.weights_at(p)
    inside = w.sum(axis=1) > 0
    assert inside.sum() > 50
    raw = element_densities(composite.numbers, p)
    share = raw / np.maximum(raw.sum(axis=1, keepdims=True), 1e-300)
    cut = (share > 0) & (share < 0.05)
    assert cut.any()                              # some shares are dropped, the rest not renormalised
    kept = np.where(cut, 0.0, share)
    for k in range(2):
        assert np.allclose(w[:, k], kept[:, composite.element_entry == k].sum(axis=1))
    assert np.all(w.sum(axis=1)[inside] <= 1 + 1e-12) and np.any(w.sum(axis=1)[inside] < 1)


def test_untextured_components_inherit_per_placement(tmp_path):
    path = tmp_path / "b.pov"
    path.write_text("""
#declare B = blob { sphere { 0, 1, 1 } sphere { x, 1, 1 pigment { rgb x } } }
#declare H = union { object { B } }
union { object { H translate -2 * x } object { H scale <-1, 1, 1> translate 2 * x }
        pigment { gradient x } }
""")
    scene = load_scene(str(path))
    PreparedScene(scene)
    left, right = (obj.target.items[0].target for obj in scene.objects[0].items)
    assert isinstance(left, TexturedBlob) and left is not right     # the second placement got a copy
    assert all(isinstance(b.texture, BlobTextures) for b in (left, right))
    # the inherited gradient is read in world space: each copy's entry undoes its own placement
    inherited = [next(t for t in b.texture.entries if t is not b.components[0].texture) for b in (left, right)]
    assert not np.allclose(inherited[0].transform.matrix, inherited[1].transform.matrix)
