"""POV-Ray's function language, compiled to vectorized numpy code."""
from .expr import Apply, Call, Num, Op, Var
from .compile import Function, FunctionError, compile_function, fold

__all__ = ["Apply", "Call", "Function", "Num", "Op", "Var", "FunctionError", "compile_function", "fold"]
