"""POV-Ray's noise, checked against values POV-Ray 3.7.0.10 printed itself.

tests/data/povray_noise_samples.txt was made by rendering scenes that
``#debug str(F(x, y, z), 0, 9)`` for each function and point listed, with the
noise generator named in each section header.
"""
import re
from pathlib import Path

import numpy as np
import pytest

from tracer import noise

from oracles import noise as oracle_noise

SAMPLES = Path(__file__).with_name("data") / "povray_noise_samples.txt"


def sections():
    out, name = {}, None
    for line in SAMPLES.read_text().splitlines():
        if line.startswith("## "):
            name = line[3:]
            out[name] = []
        elif line and not line.startswith("#") and name:
            out[name].append([float(v) for v in line.split()])
    return {k: np.array(v) for k, v in out.items()}


def evaluate(name, p):
    x, y, z = p[:, 0], p[:, 1], p[:, 2]
    gen = re.search(r"noise_generator (\d)", name)
    if name.startswith("f_noise3d"):
        return noise.noise(x, y, z, int(gen.group(1)))
    args = [float(v) for v in re.search(r"\(x,y,z, ([^)]*)\)", name).group(1).split(",")]
    if name.startswith("f_ridged_mf"):
        return noise.ridged_multifractal(x, y, z, *args)
    if name.startswith("f_hetero_mf"):
        return noise.hetero_multifractal(x, y, z, *args)
    raise KeyError(name)


SECTIONS = sections()


@pytest.mark.parametrize("name", sorted(SECTIONS))
def test_matches_povray(name):
    rows = SECTIONS[name]
    got = evaluate(name, rows[:, :3])
    np.testing.assert_allclose(got, rows[:, 3], atol=2e-9)


def test_sections_cover_the_generators_and_the_wrap():
    assert len(SECTIONS) >= 6
    gen2 = SECTIONS[[k for k in SECTIONS if "noise_generator 2" in k and k.startswith("f_noise3d")][0]]
    assert (gen2[:, :3] < 0).any() and (np.abs(gen2[:, :3]) > 4096).any()


def test_compiled_noise_equals_the_numpy_oracle():
    """The kernels' vector noise, turbulence and turbulence warp give the numpy oracle's values to the bit."""
    rng = np.random.default_rng(4)
    p = rng.uniform(-5000, 5000, (3000, 3)) * rng.choice([1e-3, 1.0], (3000, 1))

    def values(module):
        return (module.dnoise(p[:, 0], p[:, 1], p[:, 2]), module.turbulence(p, 6, 0.5, 2.0, 2),
                module.turbulence(p, 4, 0.6, 2.1, 1),
                module.turbulence_warp(p, np.array([0.3, 0.5, 0.7]), 6, 0.5, 2.0),
                module.turbulence_warp(p, 1.0, 3, 0.7, 1.9))

    with_kernels = values(noise)
    numpy_alone = values(oracle_noise)
    for got, want in zip(with_kernels, numpy_alone):
        assert got.shape == want.shape and np.array_equal(got, want)
    assert with_kernels[0].std() > 0.05      # real noise, not a constant


def test_compiled_noise_of_every_generator_and_the_multifractals_equal_the_numpy_oracle():
    """Noise() of generators 1-3 (Perlin's), generator 3's turbulence and both multifractals (whole and
    fractional octaves) from the kernels give the numpy oracle's values to the bit."""
    rng = np.random.default_rng(9)
    p = rng.uniform(-3000, 3000, (2000, 3)) * rng.choice([1e-3, 1.0], (2000, 1))
    x, y, z = p[:, 0], p[:, 1], p[:, 2]
    pair = (noise, oracle_noise)
    got_want = [[m.noise(x, y, z, g) for m in pair] for g in (1, 2, 3)]
    got_want.append([m.turbulence(p, 5, 0.6, 2.2, 3) for m in pair])
    for g in (1, 2, 3):
        got_want.append([m.ridged_multifractal(x, y, z, 0.5, 2.0, 6, 1.0, 2.0, g) for m in pair])
        got_want.append([m.hetero_multifractal(x, y, z, 0.8, 2.5, 4.5, 0.3, 2, g) for m in pair])
    for got, want in got_want:
        assert got.shape == want.shape and np.array_equal(got, want)
    perlin = got_want[2][0]
    assert perlin.std() > 0.05 and not np.array_equal(perlin, got_want[0][0])     # generator 3 is its own noise


def test_noise_keeps_its_points_shape():
    """Noise of coordinates broadcast together has their shape, vector noise one axis more."""
    x = np.linspace(0, 3, 12).reshape(3, 4)
    assert noise.noise(x, 0.5, 1.5, 3).shape == (3, 4)
    assert noise.dnoise(x, 0.5, 1.5).shape == (3, 4, 3)
    assert noise.ridged_multifractal(x, x, 0.2, 0.5, 2.0, 6, 1.0, 2.0, 2).shape == (3, 4)
