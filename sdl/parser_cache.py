"""The built Lark parser, cached as pickled Python objects so it loads in C.

Lark can cache a built parser, but loading its cache rebuilds every action
of the LALR parse table one by one in Python: for POV-Ray's grammar about
57,000 actions in 1,000 states, 0.1 s at the start of every povc process.
Here the table is saved packed, each state's actions as one string of bytes
(``_PackedStates``), beside the rest of Lark's own serialized parser, in one
file keyed by the grammar and Lark's version; ``load`` hands the table back
to Lark while it loads the rest, and a state's actions are unpacked when the
parser first reaches it (a scene visits a few hundred of the states).  The
garbage collector is paused while the file is read: the many small objects
Lark loads would otherwise set off collections that double the time.  A
missing, damaged or foreign file costs one ordinary build.

Unpickling runs code, so the file is read only from a directory no one
else can write to: ``$XDG_CACHE_HOME/povc`` (or ``~/.cache/povc``), made
owner-only (0o700), owned by this user and writable by no group or other
user; the file itself must be this user's and writable by no one else.
Where that does not hold, the parser is built in memory and nothing is
saved.  Files are written to a temporary file in the same directory and
renamed into place (0o600), so a reader never sees half a file.
"""
from __future__ import annotations

import copyreg
import gc
import hashlib
import os
import pickle
import stat
import sys
import tempfile
from array import array

import lark
from lark import Lark
from lark.grammar import Rule
from lark.lexer import TerminalDef
from lark.parsers import lalr_analysis, lalr_parser

# Bumped when what is saved changes shape, so that old files are not read.
FORMAT = 3


def _action(name):
    """Lark's Shift and Reduce are singletons compared by identity: unpickle to them."""
    return getattr(lalr_analysis, name)


copyreg.pickle(lalr_analysis.Action, lambda action: (_action, (action.name,)))
# A rule caches its hash, and string hashes differ from process to process: rebuild rules.
copyreg.pickle(Rule, lambda r: (Rule, (r.origin, r.expansion, r.order, r.alias, r.options)))


def cache_key(grammar: str) -> str:
    """A hash of everything the saved parser depends on: the grammar, Lark, Python, the format."""
    text = f"{FORMAT}\n{lark.__version__}\n{sys.implementation.cache_tag}\n{grammar}"
    return hashlib.sha256(text.encode()).hexdigest()[:32]


def cache_dir() -> str:
    """``$XDG_CACHE_HOME/povc``, or ``~/.cache/povc`` where that is unset or not absolute."""
    base = os.environ.get("XDG_CACHE_HOME", "")
    if not os.path.isabs(base):
        base = os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(base, "povc")


def cache_path(grammar: str) -> str:
    return os.path.join(cache_dir(), f"parser-{cache_key(grammar)}.pickle")


def _private(st: os.stat_result) -> bool:
    """Owned by this user and writable by no one else."""
    return st.st_uid == os.geteuid() and not st.st_mode & (stat.S_IWGRP | stat.S_IWOTH)


def _usable_dir(path: str) -> bool:
    """Make the cache directory (0o700) if it is missing; whether it is a private directory."""
    try:
        os.makedirs(path, mode=0o700, exist_ok=True)
        st = os.lstat(path)                       # a symbolic link is refused, not followed
    except OSError:
        return False
    return stat.S_ISDIR(st.st_mode) and _private(st)


def load(grammar: str, **options) -> Lark:
    """``Lark(grammar, parser="lalr", **options)``, from the cache when it is there and safe."""
    folder = cache_dir()
    if not _usable_dir(folder):
        return Lark(grammar, parser="lalr", **options)
    key = cache_key(grammar)
    path = os.path.join(folder, f"parser-{key}.pickle")
    collecting = gc.isenabled()
    gc.disable()
    try:
        saved = _read(path)
        if saved is not None and saved.get("key") == key:
            try:
                return _from_saved(saved)
            except Exception:               # a file of another shape: build and replace it
                pass
    finally:
        if collecting:
            gc.enable()
    parser = Lark(grammar, parser="lalr", **options)
    _save(folder, path, key, parser)
    return parser


def _read(path: str):
    """The unpickled dict in ``path``, or None: missing, not this user's, writable by others, damaged."""
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NOFOLLOW", 0))
    except OSError:
        return None
    with os.fdopen(fd, "rb") as f:
        st = os.fstat(f.fileno())                # the file that was opened, not the name again
        if not stat.S_ISREG(st.st_mode) or not _private(st):
            return None
        try:
            saved = pickle.load(f)
        except Exception:                       # truncated or not a pickle at all
            return None
    return saved if isinstance(saved, dict) else None


class _PackedStates(dict):
    """Lark's ``states`` (state -> {symbol: (action, argument)}), each state's dict built from
    its packed form the first time the parser looks it up.

    A state is packed as int32 pairs (symbol index, code): a code of 0 or more shifts to that
    state, -1 - k reduces by ``rules[k]``.  Walking the states unpacks them all."""

    def __init__(self, packed: dict, symbols: list, rules: list):
        super().__init__()
        self._packed, self._symbols, self._rules = packed, symbols, rules

    def __missing__(self, state):
        pairs = array("i")
        pairs.frombytes(self._packed[state])
        symbols, rules = self._symbols, self._rules
        shift, reduce = lalr_analysis.Shift, lalr_analysis.Reduce
        actions = {symbols[pairs[i]]: (shift, code) if code >= 0 else (reduce, rules[-1 - code])
                   for i, code in zip(range(0, len(pairs), 2), pairs[1::2])}
        self[state] = actions
        return actions

    def __contains__(self, state):
        return state in self._packed

    def _whole(self) -> dict:
        """Every state unpacked: walking the table (Lark's contextual lexer does) sees all of it."""
        for state in self._packed:
            self[state]
        return self

    def __len__(self):
        return len(self._packed)

    def __iter__(self):
        return dict.__iter__(self._whole())

    def keys(self):
        return dict.keys(self._whole())

    def values(self):
        return dict.values(self._whole())

    def items(self):
        return dict.items(self._whole())


def _packed_table(table) -> dict:
    """Lark's parse table as plain data: symbol names, rules, each state's actions as bytes."""
    symbols, rules, index = {}, [], {}                 # rules by identity, as the tree builders know them
    packed = {}
    for state, actions in table.states.items():
        pairs = array("i")
        for symbol, (action, arg) in actions.items():
            pairs.append(symbols.setdefault(symbol, len(symbols)))
            if action is lalr_analysis.Shift:
                pairs.append(arg)
                continue
            if id(arg) not in index:
                index[id(arg)] = len(rules)
                rules.append(arg)
            pairs.append(-1 - index[id(arg)])
        packed[state] = pairs.tobytes()
    return {"symbols": list(symbols), "rules": rules, "states": packed,
            "start_states": dict(table.start_states), "end_states": dict(table.end_states)}


def _from_saved(saved) -> Lark:
    packed = saved["table"]
    table = lalr_parser.IntParseTable(_PackedStates(packed["states"], packed["symbols"], packed["rules"]),
                                      packed["start_states"], packed["end_states"])
    original = lalr_parser.IntParseTable.deserialize
    lalr_parser.IntParseTable.deserialize = lambda data, memo: table
    try:
        parser = Lark._load_from_dict(saved["data"], saved["memo"])
    finally:
        lalr_parser.IntParseTable.deserialize = original
    # the tree builders, keyed by the table's own rule objects (found by identity, not equality)
    lalr = parser.parser.parser.parser
    lalr.callbacks = {rule: lalr.callbacks[rule] for rule in packed["rules"]}
    return parser


def _save(folder: str, path: str, key: str, parser: Lark) -> None:
    data, memo = parser.memo_serialize([TerminalDef, Rule])
    data["parser"]["parser"] = None          # the table goes in as objects instead
    table = _packed_table(parser.parser.parser._parse_table)
    saved = {"key": key, "data": data, "memo": memo, "table": table}
    tmp = None
    try:
        fd, tmp = tempfile.mkstemp(prefix=".parser-", suffix=".tmp", dir=folder)   # mode 0o600
        with os.fdopen(fd, "wb") as f:
            pickle.dump(saved, f, protocol=pickle.HIGHEST_PROTOCOL)
        os.replace(tmp, path)
        tmp = None
    except (OSError, pickle.PicklingError, TypeError, AttributeError):
        pass                                 # no cache this time: the parser still works
    finally:
        if tmp is not None:
            try:
                os.unlink(tmp)
            except OSError:
                pass
