"""What a povc process loads before its first ray: heavy optional libraries stay off the start-up
of scenes that do not use them, and the parser's packed table is Lark's own table."""
import subprocess
import sys
from pathlib import Path

from lark import Lark

from sdl import lexer, parser_cache

ROOT = Path(__file__).resolve().parent.parent
HEAVY = ("scipy", "PIL", "matplotlib", "fontTools", "skimage", "flip_evaluator")


def test_plain_scene_loads_and_prepares_without_heavy_libraries():
    """A fresh process reads, compiles and prepares scenes/01_sphere.pov without importing scipy,
    Pillow, matplotlib, fontTools, scikit-image or FLIP (each costs tens to hundreds of ms)."""
    code = (
        "import sys, compare.cli, sdl, tracer\n"
        "from tracer.prepared_scene import PreparedScene\n"
        f"scene = sdl.load_scene({str(ROOT / 'scenes' / '01_sphere.pov')!r}, width=16, height=12)\n"
        "PreparedScene(scene)\n"
        f"print(sorted(m for m in sys.modules if m.split('.')[0] in {HEAVY!r}))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT,
                         check=True)
    assert out.stdout.strip() == "[]", out.stdout


def test_packed_table_unpacks_to_larks_own_actions():
    """Every state of the saved, packed table gives the actions of the table Lark builds."""
    grammar = lexer._grammar_text()
    built = Lark(grammar, parser="lalr", lexer=lexer._ListLexer, start=lexer.STARTS,
                 maybe_placeholders=True).parser.parser._parse_table
    packed = parser_cache._packed_table(built)
    states = parser_cache._PackedStates(packed["states"], packed["symbols"], packed["rules"])
    assert 5 in states and len(states) == len(built.states)
    assert states[5] == built.states[5]                       # one state, unpacked on its own
    assert dict(states.items()) == built.states               # and the whole table
