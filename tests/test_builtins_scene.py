"""The project scene of built-ins (scenes/135_builtins_debug.pov): every line it prints with #debug
is POV-Ray's, line by line (its picture is compared with the other project scenes')."""
from pathlib import Path

from debug_output import povc_lines, povray_lines

SCENE = Path(__file__).parent.parent / "scenes" / "135_builtins_debug.pov"


def test_every_debug_line_matches_povray(povray, tmp_path):
    scene = tmp_path / SCENE.name           # parsed in a folder of its own (POV-Ray writes its image there)
    scene.write_text(SCENE.read_text())
    extra = [f"+L{povray.include_dir}"] if povray.include_dir else []
    expected = povray_lines(povray, scene, *extra)
    assert len(expected) > 100
    assert povc_lines(scene) == expected
