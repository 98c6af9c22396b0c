"""``povc diff``: idiff's thresholds and exit codes, on synthetic image pairs."""
import numpy as np
import pytest

from compare.cli import main
from compare.diff import Thresholds, compare_arrays
from compare.images import read_image, write_uint8


@pytest.fixture
def pair(tmp_path):
    """A function writing a reference and a copy with ``changed`` pixels off by ``by``/255."""
    def make(changed=0, by=1, size=(10, 10)):
        a = np.full((*size, 3), 100, np.uint8)
        b = a.copy()
        b.reshape(-1, 3)[:changed, 1] += by
        pa, pb = tmp_path / "a.png", tmp_path / "b.png"
        write_uint8(pa, a), write_uint8(pb, b)
        return str(pa), str(pb)
    return make


def diff(*args):
    return main(["diff", *map(str, args)])


def test_identical_images_pass(pair, capsys):
    assert diff(*pair()) == 0
    out = capsys.readouterr().out
    assert out.strip().splitlines()[-1] == "PASS" and "Max error" in out


def test_any_difference_fails_by_default(pair, capsys):
    assert diff(*pair(changed=1)) == 2
    out = capsys.readouterr().out
    assert "FAILURE" in out and "@ (0, 0, G)" in out and "1 pixels (1%) over 1e-06" in out


def test_fail_threshold_in_float_units(pair):
    a, b = pair(changed=5, by=2)  # 2/255 = 0.00784
    assert diff(a, b, "--fail", "0.008", "--warn", "0.008") == 0
    assert diff(a, b, "--fail", "0.007", "--warn", "0.008") == 2


def test_warning_between_warn_and_fail(pair):
    a, b = pair(changed=5, by=2)
    assert diff(a, b, "--fail", "0.01", "--warn", "0.005") == 1


def test_failpercent_and_warnpercent_allow_a_share(pair):
    a, b = pair(changed=5, by=2)  # 5% of 100 pixels
    assert diff(a, b, "--failpercent", "5") == 1        # not failing; still over warn
    assert diff(a, b, "--failpercent", "5", "--warnpercent", "5") == 0
    assert diff(a, b, "--failpercent", "4.9") == 2


def test_hardfail_overrides_failpercent(pair):
    a, b = pair(changed=1, by=40)  # 40/255 = 0.157
    assert diff(a, b, "--failpercent", "50", "--warnpercent", "50") == 0
    assert diff(a, b, "--failpercent", "50", "--warnpercent", "50", "--hardfail", "0.1") == 2
    assert diff(a, b, "--failpercent", "50", "--warnpercent", "50", "--hardwarn", "0.1") == 1


def test_size_mismatch_is_3(tmp_path, capsys):
    write_uint8(tmp_path / "a.png", np.zeros((4, 4, 3), np.uint8))
    write_uint8(tmp_path / "b.png", np.zeros((4, 5, 3), np.uint8))
    assert diff(tmp_path / "a.png", tmp_path / "b.png") == 3
    assert "differ in size" in capsys.readouterr().out


def test_missing_file_is_4(pair, tmp_path, capsys):
    a, _ = pair()
    assert diff(a, tmp_path / "absent.png") == 4
    assert "absent.png" in capsys.readouterr().out
    (tmp_path / "junk.png").write_bytes(b"not an image")
    assert diff(a, tmp_path / "junk.png") == 4


def test_out_writes_difference_images(pair, tmp_path):
    a, b = pair(changed=3, by=10)
    assert diff(a, b, "--out", tmp_path / "d") == 2
    plain, amplified = read_image(tmp_path / "d" / "diff.png"), read_image(tmp_path / "d" / "diff_x16.png")
    assert plain.reshape(-1, 3)[0].tolist() == [0, 10, 0]
    assert amplified.reshape(-1, 3)[0].tolist() == [0, 160, 0]
    assert amplified.reshape(-1, 3)[50].tolist() == [0, 0, 0]


def test_statistics():
    a = np.zeros((2, 2, 3), np.float32)
    b = a.copy()
    b[1, 0, 2] = 0.5
    r = compare_arrays(a, b, Thresholds())
    assert r.max_error == 0.5 and r.max_at == (0, 1, 2)
    assert r.mean_error == pytest.approx(0.5 / 12)
    assert r.nfail == r.nwarn == 1 and r.pixels == 4 and r.code == 2
    assert compare_arrays(a, a).psnr == float("inf")
