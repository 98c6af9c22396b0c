"""warp { } in a normal: the point goes through the warps as a pigment's, the normal turns by the
transforms alone (POV-Ray's Warp_EPoint, Warp_Normal, UnWarp_Normal); against POV-Ray:
scenes/92_normal_warps.pov."""
import numpy as np

from sdl import parse_text
from tracer import IDENTITY, Transform
from tracer.normals import Normal, perturb
from tracer.patterns.warps import RepeatWarp, TurbulenceWarp

P = np.array([[0.3, 0.7, -1.2], [2.5, -0.4, 0.9], [-1.1, 0.2, 0.4]])
N = np.array([[0.0, 1.0, 0.0], [0.6, 0.0, -0.8], [0.0, 0.0, -1.0]])


def normal_of(block):
    scene = parse_text("#version 3.7;\nsphere { 0, 1 normal { " + block + " } }")
    return scene.objects[0].texture.normal


def test_sdl_keeps_warps_in_order_with_the_transforms_written_before_them():
    nrm = normal_of("bumps 0.5 scale 2 warp { turbulence 0.3 } rotate 10 * y")
    assert nrm.kind == "bumps" and not nrm.compiled       # a warped bumps is the numpy path's
    turbulence, scale = nrm.warps
    assert isinstance(turbulence, TurbulenceWarp) and np.allclose(turbulence.turbulence, 0.3)
    assert np.allclose(scale.matrix[:3, :3], np.diag([2.0, 2.0, 2.0]))
    assert np.allclose(nrm.transform.matrix, Transform.rotate((0, 10, 0)).matrix)


def test_the_point_is_warped_and_the_normal_turned_by_the_transform_before_the_warp_only():
    scale = Transform.scale((2.0, 0.5, 1.0))
    warp = RepeatWarp(0, 0.7, offset=(0.0, 0.3, 0.0), flip=(-1.0, 1.0, 1.0))
    warped = Normal("bumps", 0.8).transformed(scale).warped(warp)
    q = scale.inverse_point(warp.warp_points(P))
    want = perturb(Normal("bumps", 0.8).transformed(scale), scale, N, q)
    assert np.allclose(perturb(warped, IDENTITY, N, P), want)
    # the warp matters: without it the normals differ
    assert not np.allclose(perturb(Normal("bumps", 0.8).transformed(scale), scale, N, scale.inverse_point(P)), want)


def test_repeat_warp_gives_each_block_the_first_blocks_normals():
    nrm = normal_of("wrinkles 0.9 scale 0.3 warp { repeat x * 0.5 }")
    shifted = P + np.array([1.0, 0.0, 0.0])                  # two blocks along, not flipped
    assert np.allclose(perturb(nrm, IDENTITY, N, P), perturb(nrm, IDENTITY, N, shifted))
    plain = normal_of("wrinkles 0.9 scale 0.3")
    assert not np.allclose(perturb(plain, IDENTITY, N, P), perturb(plain, IDENTITY, N, shifted))


def test_a_warp_in_a_normal_map_entry_acts_in_the_maps_space():
    nrm = normal_of("gradient x normal_map { [0 bumps 0.7 warp { repeat y * 0.5 }] [1 bumps 0.7] } scale 4")
    lone = normal_of("bumps 0.7 warp { repeat y * 0.5 }").transformed(Transform.scale((4.0, 4.0, 4.0)))
    # near x = 0 the map is all its first entry
    p = np.array([[0.001, 0.3, 0.2], [0.001, 1.3, -0.7]])
    n = N[:2]
    assert np.allclose(perturb(nrm, IDENTITY, n, p), perturb(lone, IDENTITY, n, p), atol=1e-3)
