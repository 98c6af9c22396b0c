"""#if, #ifdef, #ifndef, #else, #elseif, #while, #for, #switch, #case, #range, #break, #end.

An open block is a ``Control`` on its frame; a false branch is skipped raw,
a loop jumps back to the index its ``Control`` remembers.
"""
from __future__ import annotations

from dataclasses import dataclass

from ..errors import SceneError
from ..lexer import PovToken
from ..values import truth


@dataclass
class Control:
    """An open #if/#while/#for/#switch in a frame."""
    kind: str
    token: PovToken
    resume: int = 0          # #while: index of its condition; #for: index of its body
    var: str = ""            # #for
    stop: float = 0.0
    step: float = 1.0
    rounds: int = 0          # loops: how many times it has gone back
    value: float = 0.0       # #switch: the value its cases test
    opening: bool = False    # #switch: still before its first #case or #range


# How many times one #while or #for may go round before povc stops it as endless (the
# option Max_Loop_Iterations=N, sdl.load_scene's max_loop_iterations, raises it).
MAX_LOOP_ITERATIONS = 10_000_000


class Conditionals:
    """The control-flow directives."""

    max_loop_iterations = MAX_LOOP_ITERATIONS

    def _count_round(self, control):
        control.rounds += 1
        if control.rounds >= self.max_loop_iterations:
            raise SceneError.at(control.token, f"#{control.kind} has gone round {control.rounds} times: "
                                "stopped as endless (raise the limit with Max_Loop_Iterations=N)")

    def _condition(self, after, what) -> bool:
        tokens = self._collect_parens(after, what)
        value = self.evaluate(tokens, "expression")
        try:
            return truth(value)
        except ValueError as e:
            raise SceneError.at(tokens[1] if len(tokens) > 1 else tokens[0], str(e)) from None

    # conditionals
    def _d_if(self, tok, hash_tok):
        self._branch(tok, self._condition(tok, "#if"))

    def _d_ifdef(self, tok, hash_tok):
        self._branch(tok, self._defined_test(tok))

    def _d_ifndef(self, tok, hash_tok):
        self._branch(tok, not self._defined_test(tok))

    def _defined_test(self, tok) -> bool:
        self._expect_raw("LPAR", tok, f"'(' after #{tok}")
        name = self._raw()
        if name is None or name.type == "RPAR":
            raise SceneError.at(name or tok, f"expected an identifier in #{tok}")
        if name.type != "IDENTIFIER":
            self._expect_raw("RPAR", name, "')'")
            return False
        found = self._is_defined(name)
        self._expect_raw("RPAR", name, "')'")
        return found

    def _branch(self, tok, taken):
        """Enter the first true branch of an #if chain, or skip the whole chain."""
        while not taken:
            name, at = self._skip(tok, stop_at=("else", "elseif"))
            if name == "end":
                return
            taken = name == "else" or self._condition(at, "#elseif")
        self._current().controls.append(Control("if", tok))

    def _d_else(self, tok, hash_tok):
        if self._open_switch(tok) is not None:
            raise SceneError.at(tok, "Mis-matched '#else'.")
        f = self._current()
        control = f.controls[-1] if f.controls else None
        if control is None or control.kind not in ("if", "switch"):
            raise SceneError.at(tok, "#else without #if")
        if control.kind == "switch":
            return                      # falling through into the default case
        self._skip(tok)
        f.controls.pop()

    def _d_elseif(self, tok, hash_tok):
        f = self._current()
        if not f.controls or f.controls[-1].kind != "if":
            raise SceneError.at(tok, "#elseif without #if")
        self._skip(tok)
        f.controls.pop()

    # loops
    def _d_while(self, tok, hash_tok):
        f = self._current()
        resume = f.pos
        if self._condition(tok, "#while"):
            f.controls.append(Control("while", tok, resume))
        else:
            self._skip(tok)

    def _d_for(self, tok, hash_tok):
        opener = self._expect_raw("LPAR", tok, "'(' after #for")
        var = self._expect_raw("IDENTIFIER", opener, "a loop variable")
        comma = self._expect_raw("COMMA", var, "','")
        rest = self._collect_balanced(comma.retyped("LPAR", None), "LPAR", "RPAR")
        bounds = self.evaluate(rest, "arguments")
        if len(bounds) not in (2, 3) or not all(isinstance(b, float) for b in bounds):
            raise SceneError.at(tok, "#for needs (variable, start, end [, step]) with float bounds")
        start, stop = bounds[0], bounds[1]
        step = bounds[2] if len(bounds) == 3 else 1.0
        if step == 0:
            raise SceneError.at(tok, "#for step must not be zero")
        self._scope(local=True)[str(var)] = start
        f = self._current()
        if self._for_continues(start, stop, step):
            f.controls.append(Control("for", tok, f.pos, str(var), stop, step))
        else:
            self._skip(tok)

    @staticmethod
    def _for_continues(value, stop, step):
        return value <= stop + 1e-10 if step > 0 else value >= stop - 1e-10

    def _d_end(self, tok, hash_tok):
        if self._open_switch(tok) is not None:
            raise SceneError.at(tok, "Mis-matched '#end'.")
        f = self._current()
        if not f.controls:
            raise SceneError.at(tok, "#end without an open #if, #while, #for or #switch")
        control = f.controls[-1]
        if control.kind in ("while", "for"):
            self.count_pass(control.token)
        if control.kind == "while":
            self._count_round(control)
            f.pos = control.resume
            if not self._condition(control.token, "#while"):
                f.controls.pop()
                self._skip(control.token)
        elif control.kind == "for":
            value = self.lookup(control.var)
            if not isinstance(value, float):
                raise SceneError.at(control.token, f"#for variable '{control.var}' is no longer a float")
            if value + control.step == value:
                raise SceneError.at(control.token, f"the #for step {control.step:g} no longer changes "
                                    f"the loop variable '{control.var}' (at {value:g}): the loop "
                                    "would never end")
            value += control.step
            self._scope(local=True)[control.var] = value
            if self._for_continues(value, control.stop, control.step):
                self._count_round(control)
                f.pos = control.resume
            else:
                f.controls.pop()
        else:
            f.controls.pop()

    def _d_break(self, tok, hash_tok):
        f = self._current()
        for depth, control in enumerate(reversed(f.controls)):
            if control.kind in ("switch", "while", "for"):
                for _ in range(depth + 1):
                    self._skip(tok)
                del f.controls[len(f.controls) - depth - 1:]
                return
        raise SceneError.at(tok, "#break outside #switch, #while or #for")

    # switch
    def _d_switch(self, tok, hash_tok):
        """As POV-Ray: directives and macro calls between ``#switch (V)`` and its first #case or
        #range run; anything else there (an object, a number) is an error."""
        tokens = self._collect_parens(tok, "#switch")
        value = self.evaluate(tokens, "expression")
        if not isinstance(value, float):
            raise SceneError.at(tokens[1], "#switch needs a float")
        control = Control("switch", tok, value=value, opening=True)
        self._current().controls.append(control)
        out = self.next()                   # runs what stands before the first case, then it
        if control.opening:
            raise SceneError.at(out or tok, "#switch not followed by #case or #range.")
        if out is not None:                 # the first token of the chosen case (or after #end)
            self.pushback.append(out)

    def _open_switch(self, tok):
        """The #switch whose first case ``tok`` is, if the frame's innermost block is one."""
        f = self._current()
        control = f.controls[-1] if f.controls else None
        return control if control is not None and control.kind == "switch" and control.opening else None

    def _first_case(self, control, tok):
        """The first #case or #range of ``control``: enter the first case that matches (or #else),
        or skip the whole #switch."""
        f = self._current()
        f.controls.pop()
        control.opening = False
        name, at = str(tok), tok
        while name != "else" and not self._case_matches(at, name, control.value):
            name, at = self._skip(control.token, stop_at=("case", "range", "else"))
            if name == "end":
                return
        f.controls.append(Control("switch", control.token))

    def _case_matches(self, at, name, value) -> bool:
        tokens = self._collect_parens(at, f"#{name}")
        args = self.evaluate(tokens, "arguments")
        if not all(isinstance(a, float) for a in args) or len(args) != (1 if name == "case" else 2):
            raise SceneError.at(at, f"#{name} needs {'a float' if name == 'case' else 'two floats'}")
        if name == "case":
            return abs(args[0] - value) <= 1e-10
        return args[0] <= value <= args[1]

    def _fall_through(self, tok, hash_tok):
        opening = self._open_switch(tok)
        if opening is not None:
            return self._first_case(opening, tok)
        f = self._current()
        if not f.controls or f.controls[-1].kind != "switch":
            raise SceneError.at(tok, f"#{tok} outside #switch")
        self._collect_parens(tok, f"#{tok}")      # the next case runs too (no #break)

    _d_case = _d_range = _fall_through
