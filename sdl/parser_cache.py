"""The built Lark parser, cached as pickled Python objects so it loads in C.

Lark can cache a built parser, but loading its cache rebuilds every action
of the LALR parse table one by one in Python: for POV-Ray's grammar about
57,000 actions in 1,000 states, 0.1 s at the start of every povc process.
Here the table is pickled as the objects Lark uses (states, actions, rules)
beside the rest of Lark's own serialized parser, in one file keyed by the
grammar and Lark's version; ``load`` hands the table back to Lark while it
loads the rest.  A missing or unreadable file costs one ordinary build.
"""
from __future__ import annotations

import copyreg
import hashlib
import os
import pickle
import tempfile

import lark
from lark import Lark
from lark.grammar import Rule
from lark.lexer import TerminalDef
from lark.parsers import lalr_analysis, lalr_parser


def _action(name):
    """Lark's Shift and Reduce are singletons compared by identity: unpickle to them."""
    return getattr(lalr_analysis, name)


copyreg.pickle(lalr_analysis.Action, lambda action: (_action, (action.name,)))
# A rule caches its hash, and string hashes differ from process to process: rebuild rules.
copyreg.pickle(Rule, lambda r: (Rule, (r.origin, r.expansion, r.order, r.alias, r.options)))


def cache_path(grammar: str) -> str:
    key = hashlib.sha256(f"{lark.__version__}\n{grammar}".encode()).hexdigest()[:24]
    return os.path.join(tempfile.gettempdir(), f".povc_parser_{key}.pickle")


def load(grammar: str, **options) -> Lark:
    """``Lark(grammar, parser="lalr", **options)``, from the cache when it is there."""
    path = cache_path(grammar)
    try:
        with open(path, "rb") as f:
            saved = pickle.load(f)
        return _from_saved(saved)
    except Exception:                       # missing, stale or damaged: build and save
        parser = Lark(grammar, parser="lalr", **options)
        _save(path, parser)
        return parser


def _from_saved(saved) -> Lark:
    original = lalr_parser.IntParseTable.deserialize
    lalr_parser.IntParseTable.deserialize = lambda data, memo: saved["table"]
    try:
        parser = Lark._load_from_dict(saved["data"], saved["memo"])
    finally:
        lalr_parser.IntParseTable.deserialize = original
    # the tree builders, keyed by the table's own rule objects (found by identity, not equality)
    lalr = parser.parser.parser.parser
    lalr.callbacks = {rule: lalr.callbacks[rule] for rule in saved["rules"]}
    return parser


def _save(path: str, parser: Lark) -> None:
    data, memo = parser.memo_serialize([TerminalDef, Rule])
    data["parser"]["parser"] = None          # the table goes in as objects instead
    table = parser.parser.parser._parse_table
    rules = list({arg for actions in table.states.values() for action, arg in actions.values()
                  if action is lalr_analysis.Reduce})
    saved = {"data": data, "memo": memo, "table": table, "rules": rules}
    try:
        fd, tmp = tempfile.mkstemp(prefix=".povc_parser_", dir=os.path.dirname(path))
        with os.fdopen(fd, "wb") as f:
            pickle.dump(saved, f, protocol=pickle.HIGHEST_PROTOCOL)
        os.replace(tmp, path)
    except (OSError, pickle.PicklingError, TypeError, AttributeError):
        pass
