"""The ``// povc:`` scene header: thresholds, options and reasons."""
import pytest

from compare.expectations import (DEFAULT_FAIL_PCT, DEFAULT_WARN_PCT, ExpectationError,
                                  Expectations, parse_header, read_expectations)


def test_no_header_gives_the_defaults():
    e = parse_header("#version 3.7;\nsphere { 0, 1 }\n")
    assert e == Expectations()
    assert (e.fail_pct, e.warn_pct, e.max_diff) == (DEFAULT_FAIL_PCT, DEFAULT_WARN_PCT, None)
    assert (DEFAULT_FAIL_PCT, DEFAULT_WARN_PCT) == (99.5, 99.9)


def test_the_documented_example():
    e = parse_header('// A scene.\n'
                     '// povc: fail-pct=99.0 warn-pct=99.5 options="+W320 +H240" '
                     'reason="isosurface with max_gradient warning"\n'
                     '#version 3.7;\n')
    assert (e.fail_pct, e.warn_pct) == (99.0, 99.5)
    assert e.options == ("+W320", "+H240")
    assert e.reason == "isosurface with max_gradient warning"


def test_several_lines_add_up_and_blank_lines_are_header():
    e = parse_header("//povc: fail-pct=98\n\n//   povc: options=+W64 max-diff=40\n"
                     "// povc: options='+H48'\n")
    assert e.fail_pct == 98 and e.warn_pct == DEFAULT_WARN_PCT
    assert e.options == ("+W64", "+H48") and e.max_diff == 40


def test_only_the_header_counts():
    e = parse_header("#version 3.7;\n// povc: fail-pct=1\n")
    assert e.fail_pct == DEFAULT_FAIL_PCT


def test_a_lone_fail_pct_above_the_default_warn_raises_it():
    assert parse_header("// povc: fail-pct=99.95\n").warn_pct == 99.95


@pytest.mark.parametrize("line, words", [
    ("// povc: fail-pc=99", ["unknown key", "fail-pc"]),
    ("// povc: fail-pct=lots", ["fail-pct", "number"]),
    ("// povc: warn-pct=101", ["warn-pct", "0..100"]),
    ("// povc: fail-pct=99 warn-pct=98", ["below"]),
    ("// povc: options=\"+Zap\"", ["+Zap"]),
    ("// povc: reason", ["key=value"]),
    ('// povc: reason="unclosed', ["quotation"]),
])
def test_mistakes_are_errors_with_the_line(line, words):
    with pytest.raises(ExpectationError) as e:
        parse_header("// header\n" + line + "\n", "s.pov")
    text = str(e.value)
    assert text.startswith("s.pov")
    assert all(w in text for w in words), text


def test_read_from_a_file(tmp_path):
    path = tmp_path / "s.pov"
    path.write_text("// povc: warn-pct=99.95 reason=\"fine grain\"\nsphere { 0, 1 }\n")
    e = read_expectations(path)
    assert e.warn_pct == 99.95 and e.reason == "fine grain"
    assert e.thresholds() == {"fail_pct": 99.5, "warn_pct": 99.95, "max_diff": None}
