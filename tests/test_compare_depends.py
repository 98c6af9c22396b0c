"""Finding the files a scene depends on (the reference cache key)."""
from compare.depends import scene_files, strip_comments


def labels(files):
    return [label for label, _ in files]


def test_comments_are_dropped_strings_kept():
    text = 'a // #include "x.inc"\n/* #include "y.inc" */ "// not a comment"'
    stripped = strip_comments(text)
    assert "x.inc" not in stripped and "y.inc" not in stripped
    assert '"// not a comment"' in stripped


def test_includes_are_followed_recursively_and_in_search_order(tmp_path):
    scene_dir, lib = tmp_path / "scene", tmp_path / "lib"
    scene_dir.mkdir(), lib.mkdir()
    (scene_dir / "s.pov").write_text('#include "a.inc"\n// #include "ignored.inc"\n')
    (lib / "a.inc").write_text('#include "b"\n')            # extension appended
    (lib / "b.inc").write_text("#declare B = 1;\n")
    (scene_dir / "b.inc").write_text("#declare B = 2;\n")  # the scene folder wins
    files = dict(scene_files(scene_dir / "s.pov", [scene_dir, lib]))
    assert set(files) == {"<scene>", "#include a.inc", "#include b"}
    import hashlib
    assert files["#include b"] == hashlib.sha256(b"#declare B = 2;\n").hexdigest()


def test_missing_include_and_referenced_data_file(tmp_path):
    (tmp_path / "tex.png").write_bytes(b"not really a png")
    (tmp_path / "s.pov").write_text('#include "nope.inc"\n'
                                    'plane { y, 0 pigment { image_map { png "tex.png" } } }\n')
    files = dict(scene_files(tmp_path / "s.pov", [tmp_path]))
    assert files["#include nope.inc"] == "missing"
    assert "file tex.png" in files


def test_computed_include_hashes_every_inc_file(tmp_path):
    (tmp_path / "s.pov").write_text('#declare N = "a.inc";\n#include N\n')
    (tmp_path / "a.inc").write_text("")
    (tmp_path / "other.inc").write_text("")
    found = labels(scene_files(tmp_path / "s.pov", [tmp_path]))
    assert any(l.endswith("other.inc") for l in found)


def test_include_cycles_terminate(tmp_path):
    (tmp_path / "s.pov").write_text('#include "a.inc"\n')
    (tmp_path / "a.inc").write_text('#include "b.inc"\n')
    (tmp_path / "b.inc").write_text('#include "a.inc"\n')
    assert len(scene_files(tmp_path / "s.pov", [tmp_path])) == 3
