"""povc ray: one pixel's primary ray, every node's interval list, the final hit."""
import re
from pathlib import Path

from compare.cli import main

SCENES = Path(__file__).resolve().parent.parent / "scenes"


def test_hollow_shell_shows_two_intervals(capsys):
    """The ray through the hollow shell's centre leaves the difference two separate intervals."""
    assert main(["ray", str(SCENES / "12_csg_noncontiguous.pov"), "80", "60", "+W160", "+H120"]) == 0
    out = capsys.readouterr().out
    line = next(l for l in out.splitlines() if l.startswith("difference"))
    assert len(re.findall(r"\(([\d.]+) \w+@\d+:\d+ \.\. ([\d.]+) \w+@\d+:\d+\)", line)) == 2
    hit = out.splitlines()[-1]
    assert hit.startswith("hit: t=") and "sphere" in hit and ":9:3" in hit


def test_pixel_outside_the_image_is_an_error(capsys):
    assert main(["ray", str(SCENES / "01_sphere.pov"), "500", "5", "+W160", "+H120"]) == 1
    assert "outside" in capsys.readouterr().err


def test_isosurface_gradient_warning_is_reported(capsys, tmp_path):
    """A max_gradient set too low is reported as POV-Ray reports it, with the object's location."""
    assert main(["render", str(SCENES / "26_iso_max_gradient.pov"), "+W80", "+H60",
                 "-o", str(tmp_path / "x.png")]) == 0
    err = capsys.readouterr().err
    assert re.search(r"26_iso_max_gradient\.pov:\d+:\d+: warning: the maximum gradient found was [\d.]+", err)
    assert "may contain holes" in err
