"""The import graph of tracer/, sdl/ and compare/: no cycles, the layers' direction, and no import
inside a function that is not a declared, commented deferral of a heavy dependency.

The graph is read from the sources with ``ast`` (nothing is imported): an edge for every
``import``, at module level or inside a function, to the most specific project module it names,
and to the packages above that module which the importer is not itself inside (importing
``a.b.c`` runs ``a/b/__init__.py``).  A package whose ``__init__`` imports every module of its
folder (a registry: ``pkgutil.iter_modules(__path__)``, as ``tracer/shapes`` and
``tracer/patterns`` do) gets an edge to each of them.
"""
from __future__ import annotations

import ast
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
LAYERS = ("tracer", "sdl", "compare")       # each may import those before it, never those after

# Third-party libraries imported inside functions on purpose, by top-level name: each costs
# start-up time (measured on the project machine, 2 shared cores) that a process which does not
# use it should not pay.  Every such import says so in a comment.
DEFERRED_LIBRARIES = {
    "OpenImageIO": "~45 ms: only behind tracer/openimageio.py; parsing and --help touch no image",
    "matplotlib": "~0.5 s: only when a plot is drawn (bench plots, explain pages)",
    "skimage": "~0.3 s: SSIM, only in comparisons",
    "flip_evaluator": "5-20 ms and its extension: kept off povc render (tests/test_startup.py)",
    "scipy": "0.2-0.4 s: adaptive sampling's quantiles, the photon map's kd-tree",
    "PIL": "15-50 ms: palette images only",
    "fontTools": "~30 ms: text objects only",
    "tqdm": "30-50 ms: a progress bar, on a terminal only",
    "dask": "0.1-0.3 s, the optional extra povc[cluster]: --cluster only",
    "distributed": "0.2-0.4 s, the optional extra povc[cluster]: --cluster only",
    "numba": "0.2-0.5 s: only the kernel build and the just-in-time fallback",
}

# Project modules imported inside functions on purpose (importer, imported): povc's other
# commands' own modules, which would cost povc render's start-up ~45 ms (the suite's and the
# cluster jobs') and 10-40 ms (povc ray's with tracer.explain, diff's, compare's metrics).
DEFERRED_MODULES = {
    ("compare.cli", "compare.cluster_jobs"),
    ("compare.cli", "compare.diff"),
    ("compare.cli", "compare.discover"),
    ("compare.cli", "compare.images"),
    ("compare.cli", "compare.live_report"),
    ("compare.cli", "compare.metrics"),
    ("compare.cli", "compare.ray"),
    ("compare.cli", "compare.report"),
    ("compare.cli", "compare.suite"),
}

# Function-level imports in the kernel sources (tracer/compiled/**, tracer/shapes/*.py), which
# the task that wrote this test could not edit: editing them makes the compiled extension stale.
KERNEL_SOURCE_LEFTOVERS = {
    # numba kept off start-up, and the edge that closes the compiled package's cycle (below)
    ("tracer.compiled", "tracer.compiled.jitted"),
    # the build tool's own imports: nothing stops them moving to its top
    ("tracer.compiled.build", "tracer.compiled"),
    ("tracer.compiled.build", "tracer.compiled.jit"),
    ("tracer.compiled.build", "tracer.compiled.kernels"),
    ("tracer.compiled.build", "warnings"),
    ("tracer.compiled.build", "numba.pycc"),     # a numba deferral without its comment
    # the isosurface's numpy-path helpers: no cycle stops them moving to the module's top
    ("tracer.shapes.isosurface", "tracer.functions.intervals"),
    ("tracer.shapes.isosurface", "tracer.functions.gradient"),
}

# The one cycle left, in kernel sources: tracer/compiled/__init__.py's just_in_time() imports
# `jitted`, which imports the kernels, whose shape modules import the package for compiled.get().
# Without this edge the graph must be acyclic.
KNOWN_CYCLE_EDGE = ("tracer.compiled", "tracer.compiled.jitted")


@dataclass(frozen=True)
class Import:
    """One imported name: where (module, path, line), what (a dotted name), inside a function?"""
    module: str
    path: Path
    line: int
    target: str
    in_function: bool


def module_files() -> dict[str, Path]:
    """Every module of the three packages, by dotted name."""
    out = {}
    for layer in LAYERS:
        for path in sorted((ROOT / layer).rglob("*.py")):
            parts = list(path.relative_to(ROOT).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts.pop()
            out[".".join(parts)] = path
    return out


def _imports_of(node, in_function=False):
    """(import statement, inside a function?) for every import under ``node``."""
    for child in ast.iter_child_nodes(node):
        if isinstance(child, (ast.Import, ast.ImportFrom)):
            yield child, in_function
        yield from _imports_of(child, in_function or isinstance(
            child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)))


def _targets(module: str, is_package: bool, statement, files) -> list[str]:
    """The dotted names one statement imports (``from p import m`` names p.m when it is a module)."""
    if isinstance(statement, ast.Import):
        return [alias.name for alias in statement.names]
    if statement.level:
        base = module.split(".") if is_package else module.split(".")[:-1]
        base = base[:len(base) - (statement.level - 1)]
        source = ".".join(base + ([statement.module] if statement.module else []))
    else:
        source = statement.module
    return [f"{source}.{a.name}" if f"{source}.{a.name}" in files else source
            for a in statement.names]


def all_imports(files: dict[str, Path]) -> list[Import]:
    found = []
    for module, path in files.items():
        tree = ast.parse(path.read_text(), filename=str(path))
        for statement, in_function in _imports_of(tree):
            for target in _targets(module, path.name == "__init__.py", statement, files):
                found.append(Import(module, path, statement.lineno, target, in_function))
    return found


def project_module(name: str, files) -> str | None:
    """The project module a dotted name lies in (``tracer.image.write_image`` -> ``tracer.image``)."""
    while name and name not in files:
        name = name.rpartition(".")[0]
    return name or None


def _packages_above(name: str) -> list[str]:
    parts = name.split(".")
    return [".".join(parts[:k]) for k in range(1, len(parts))]


def import_graph(files, imports, *, skip=frozenset()) -> dict[str, set[str]]:
    """module -> the project modules importing it runs (the edges in ``skip`` left out)."""
    graph = {module: set() for module in files}
    for imp in imports:
        target = project_module(imp.target, files)
        if target is None:
            continue
        inside = set(_packages_above(imp.module))
        for reached in [target, *(p for p in _packages_above(target) if p not in inside)]:
            if reached != imp.module and (imp.module, reached) not in skip:
                graph[imp.module].add(reached)
    for module, path in files.items():
        if path.name == "__init__.py" and "pkgutil.iter_modules(__path__)" in path.read_text():
            graph[module] |= {m for m in files if m.rpartition(".")[0] == module}
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan's algorithm, iterative)."""
    index, low, on_stack, stack, found = {}, {}, set(), [], []
    for start in sorted(graph):
        if start in index:
            continue
        work = [(start, iter(sorted(graph[start])))]
        index[start] = low[start] = len(index)
        stack.append(start)
        on_stack.add(start)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is not None:
                if child not in index:
                    index[child] = low[child] = len(index)
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(sorted(graph[child]))))
                elif child in on_stack:
                    low[node] = min(low[node], index[child])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                component = []
                while True:
                    member = stack.pop()
                    on_stack.discard(member)
                    component.append(member)
                    if member == node:
                        break
                if len(component) > 1:
                    found.append(sorted(component))
    return found


def _commented(imp: Import, lines: list[str]) -> bool:
    """A comment on the import's line, on an import line of the run just above it, or on the line
    above that run."""
    if "#" in lines[imp.line - 1]:
        return True
    for text in reversed(lines[:imp.line - 1]):
        stripped = text.strip()
        if stripped.startswith("#"):
            return True
        if not stripped.startswith(("import ", "from ")):
            return False
        if "#" in stripped:
            return True
    return False


FILES = module_files()
IMPORTS = all_imports(FILES)


def _leftover(imp: Import) -> bool:
    return (imp.module, project_module(imp.target, FILES) or imp.target) in KERNEL_SOURCE_LEFTOVERS


def test_no_import_cycles_but_the_compiled_packages_own():
    """Without the one known edge (a kernel source) no module reaches itself through imports."""
    assert cycles(import_graph(FILES, IMPORTS, skip={KNOWN_CYCLE_EDGE})) == []


def test_the_known_cycle_is_still_there_and_is_found():
    """The checker finds a cycle when there is one: the compiled package's, with its edge kept."""
    found = cycles(import_graph(FILES, IMPORTS))
    assert len(found) == 1 and {"tracer.compiled", "tracer.compiled.jitted"} <= set(found[0])


def test_cycles_finds_a_two_module_loop_and_ignores_a_chain():
    assert cycles({"a": {"b"}, "b": {"a"}, "c": {"a"}}) == [["a", "b"]]
    assert cycles({"a": {"b"}, "b": {"c"}, "c": set()}) == []


def test_layers_import_in_one_direction():
    """tracer imports neither sdl nor compare; sdl does not import compare (at any depth)."""
    wrong = []
    for imp in IMPORTS:
        target = project_module(imp.target, FILES)
        if target and LAYERS.index(target.split(".")[0]) > LAYERS.index(imp.module.split(".")[0]):
            wrong.append(f"{imp.path.relative_to(ROOT)}:{imp.line} imports {imp.target}")
    assert wrong == []


def test_imports_inside_functions_are_declared_deferrals():
    """Each import inside a function is a heavy library of DEFERRED_LIBRARIES, a project module of
    DEFERRED_MODULES, or a kernel-source leftover; the first two say why in a comment."""
    undeclared, uncommented = [], []
    for imp in IMPORTS:
        if not imp.in_function or _leftover(imp):
            continue
        where = f"{imp.path.relative_to(ROOT)}:{imp.line} {imp.target}"
        target = project_module(imp.target, FILES)
        declared = ((imp.module, target) in DEFERRED_MODULES if target
                    else imp.target.split(".")[0] in DEFERRED_LIBRARIES)
        if not declared:
            undeclared.append(where)
        elif not _commented(imp, imp.path.read_text().splitlines()):
            uncommented.append(where)
    assert undeclared == [], "import at the module's top, or declare the deferral here"
    assert uncommented == [], "say in a comment why the import is deferred"


def test_every_declared_deferral_is_still_used():
    """The allow-lists hold nothing stale: each entry matches an import inside a function."""
    used_modules = {(i.module, project_module(i.target, FILES)) for i in IMPORTS if i.in_function}
    used_libraries = {i.target.split(".")[0] for i in IMPORTS
                      if i.in_function and project_module(i.target, FILES) is None}
    assert DEFERRED_MODULES - used_modules == set()
    assert set(DEFERRED_LIBRARIES) - used_libraries == set()
    assert {e for e in KERNEL_SOURCE_LEFTOVERS if e not in used_modules
            and not any(i.module == e[0] and i.target == e[1] for i in IMPORTS)} == set()


def test_the_reader_sees_function_level_and_relative_imports():
    """The graph's reader finds a known deferral and resolves a relative import to its module."""
    assert any(i.module == "tracer.openimageio" and i.target == "OpenImageIO" and i.in_function
               for i in IMPORTS)
    assert any(i.module == "compare.cli" and i.target == "compare.povray" and not i.in_function
               for i in IMPORTS)
