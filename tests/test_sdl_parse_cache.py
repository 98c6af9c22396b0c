"""Parse trees cached by token types, and Lark's parser cached as objects.

A macro or loop body is parsed once and its tree rebuilt around new tokens;
the values must still be the new ones.  The pickled parser must parse alike
in a process with other string hashes (rules cache their hashes).  The
parser's cache is read only from this user's private cache directory.
"""
import hashlib
import os
import pickle
import stat
import subprocess
import sys
import tempfile
from pathlib import Path

import lark
import pytest

from sdl import lexer, parser_cache
from sdl.loader import parse_declarations


def test_same_token_types_new_values():
    lexer._shapes.clear()
    a = lexer.parse_tokens(lexer.lex_text("1 + 2 * x", "<a>"), "expression")
    b = lexer.parse_tokens(lexer.lex_text("4 + 5 * y", "<b>"), "expression")
    leaves = lambda tree: [str(t) for t in tree.scan_values(lambda v: True)]
    assert leaves(a) == ["1", "2", "x"] and leaves(b) == ["4", "5", "y"]
    key = ("expression", tuple(t.type for t in lexer.lex_text("4 + 5 * y", "<b>")))
    assert key in lexer._shapes           # the shape is kept: the next such list is rebuilt, not parsed


def test_a_token_listed_twice_is_not_cached():
    lexer._shapes.clear()
    tokens = lexer.lex_text("3 - 1", "<c>")
    twice = [tokens[0], tokens[1], tokens[0]]           # 3 - 3: one token object, two places
    lexer.parse_tokens(twice, "expression")
    other = lexer.lex_text("7 - 2", "<d>")
    tree = lexer.parse_tokens(other, "expression")
    assert [str(t) for t in tree.scan_values(lambda v: True)] == ["7", "2"]


def test_loops_and_macros_evaluate_with_each_new_value():
    text = """
    #macro Sq(A) (A * A) #end
    #declare S = 0; #declare I = 1;
    #while (I <= 4) #declare S = S + Sq(I) + I / 2; #declare I = I + 1; #end
    """
    assert parse_declarations(text)["S"] == 1 + 4 + 9 + 16 + (1 + 2 + 3 + 4) / 2


def test_pickled_parser_parses_alike_under_other_string_hashes(tmp_path):
    script = ("import sys; from sdl import lexer;"
              "t = lexer.parse_tokens(lexer.lex_text('sphere { <1, 2, 3>, 0.5 pigment { rgb 1 } }', 'x'), 'statement');"
              "print(t.pretty())")
    outs = []
    for seed in ("1", "2", "3"):
        env = dict(os.environ, PYTHONHASHSEED=seed)
        run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env)
        assert run.returncode == 0, run.stderr
        outs.append(run.stdout)
    assert outs[0] == outs[1] == outs[2] and "sphere" in outs[0]
    assert os.path.exists(parser_cache.cache_path(lexer._grammar_text()))


# ------------------------------------------------------------------ the cache's safety
# A tiny grammar builds in milliseconds; the cache treats it as it treats POV-Ray's.
TINY = 'start: WORD+\n%import common.WORD\n%ignore " "\n'


class _Plant:
    """A pickle that, when loaded, makes the folder ``marker``: proof that a file was unpickled."""

    def __init__(self, marker):
        self.marker = marker

    def __reduce__(self):
        return (os.mkdir, (str(self.marker),))


@pytest.fixture
def cache_home(tmp_path, monkeypatch):
    home = tmp_path / "xdg"
    monkeypatch.setenv("XDG_CACHE_HOME", str(home))
    return home


def _plant(path, marker, mode=0o600):
    path.parent.mkdir(mode=0o700, parents=True, exist_ok=True)
    path.write_bytes(pickle.dumps(_Plant(marker)))
    os.chmod(path, mode)


def _parses(parser):
    return parser.parse("two words").children == ["two", "words"]


def test_cache_directory_is_made_owner_only(cache_home):
    """The per-user cache directory is created 0o700 and the file 0o600."""
    assert _parses(parser_cache.load(TINY))
    folder = cache_home / "povc"
    assert stat.S_IMODE(folder.stat().st_mode) == 0o700
    path = Path(parser_cache.cache_path(TINY))
    assert path.parent == folder and stat.S_IMODE(path.stat().st_mode) == 0o600
    assert not [p for p in folder.iterdir() if p.name.endswith(".tmp")]
    assert _parses(parser_cache.load(TINY))          # and loads back from the file


def test_file_planted_in_the_old_shared_location_is_never_loaded(cache_home, tmp_path, monkeypatch):
    """The shared temporary directory is not read, whatever is planted there."""
    shared = tmp_path / "shared-tmp"
    shared.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(shared))
    marker = tmp_path / "ran"
    for grammar in (TINY, lexer._grammar_text()):
        old_key = hashlib.sha256(f"{lark.__version__}\n{grammar}".encode()).hexdigest()[:24]
        _plant(shared / f".povc_parser_{old_key}.pickle", marker, mode=0o644)
    assert _parses(parser_cache.load(TINY))
    assert not marker.exists()


@pytest.mark.parametrize("damage", [b"", b"not a pickle", None, "other"])
def test_corrupt_truncated_or_foreign_cache_file_is_rebuilt(cache_home, damage):
    """A damaged file is ignored, the parser built anew, and the file replaced by a good one."""
    path = Path(parser_cache.cache_path(TINY))
    parser_cache.load(TINY)
    good = path.read_bytes()
    if damage is None:
        damage = good[: len(good) // 2]                  # truncated
    elif damage == "other":
        damage = pickle.dumps({"key": "someone else's", "table": None})
    path.write_bytes(damage)
    assert _parses(parser_cache.load(TINY))
    assert pickle.loads(path.read_bytes())["key"] == parser_cache.cache_key(TINY)


@pytest.mark.parametrize("mode", [0o620, 0o602, 0o666])
def test_cache_file_writable_by_others_is_not_loaded(cache_home, tmp_path, mode):
    marker = tmp_path / "ran"
    _plant(Path(parser_cache.cache_path(TINY)), marker, mode)
    assert _parses(parser_cache.load(TINY))
    assert not marker.exists()


@pytest.mark.skipif(os.geteuid() != 0, reason="only root can give a file to another user")
def test_cache_file_of_another_user_is_not_loaded(cache_home, tmp_path):
    marker = tmp_path / "ran"
    path = Path(parser_cache.cache_path(TINY))
    _plant(path, marker)
    os.chown(path, 65534, 65534)
    assert _parses(parser_cache.load(TINY))
    assert not marker.exists()


def test_cache_file_not_owned_by_this_user_is_not_loaded(cache_home, tmp_path, monkeypatch):
    """(Without root: this process pretends to be another user; the directory is refused too.)"""
    marker = tmp_path / "ran"
    _plant(Path(parser_cache.cache_path(TINY)), marker)
    monkeypatch.setattr(os, "geteuid", lambda: os.getuid() + 1)
    assert _parses(parser_cache.load(TINY))
    assert not marker.exists()


@pytest.mark.parametrize("mode", [0o770, 0o777, 0o1777])
def test_cache_directory_writable_by_others_is_not_used(cache_home, tmp_path, mode):
    """Others could swap the file there: nothing is loaded from it and nothing saved in it."""
    marker = tmp_path / "ran"
    path = Path(parser_cache.cache_path(TINY))
    _plant(path, marker)
    os.chmod(path.parent, mode)
    assert _parses(parser_cache.load(TINY))
    assert not marker.exists()
    path.unlink()
    parser_cache.load(TINY)
    assert not path.exists()


def test_cache_directory_that_is_a_link_is_not_used(cache_home, tmp_path):
    marker = tmp_path / "ran"
    elsewhere = tmp_path / "elsewhere"
    _plant(elsewhere / Path(parser_cache.cache_path(TINY)).name, marker)
    cache_home.mkdir()
    (cache_home / "povc").symlink_to(elsewhere)
    assert _parses(parser_cache.load(TINY))
    assert not marker.exists()


def test_relative_xdg_cache_home_is_ignored(monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", "relative/cache")
    assert parser_cache.cache_dir() == os.path.join(os.path.expanduser("~"), ".cache", "povc")
