"""A povc tree on disk, run as another process: what same_pixels.py and bench_commits.py share."""
from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

# run in the tree: where tracer is imported from, and which compiled kernels load
_PROBE = ("import json, tracer\n"
          "try:\n"
          "    import tracer.compiled as c\n"
          "    k = c.load()\n"
          "    kern = None if k is None else getattr(k, '__file__', None) or type(k).__name__\n"
          "except Exception:\n"
          "    kern = None\n"
          "print(json.dumps({'tracer': tracer.__file__, 'kernels': kern}))\n")


def tree_env(tree: Path) -> dict:
    """The environment that imports povc from ``tree`` first."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(tree), os.environ.get("PYTHONPATH")]))
    return env


def describe_tree(python: str, tree: Path) -> dict:
    """Where ``tracer`` is imported from in ``tree``, its compiled kernels (or None), its commit and
    whether it has uncommitted changes."""
    proc = subprocess.run([python, "-c", _PROBE], cwd=tree, env=tree_env(tree), capture_output=True, text=True)
    if proc.returncode != 0:
        raise SystemExit(f"cannot import tracer from {tree} with {python}:\n{proc.stderr}")
    info = json.loads(proc.stdout.strip().splitlines()[-1])
    git = lambda *a: subprocess.run(["git", "-C", str(tree), *a], capture_output=True, text=True).stdout.strip()
    info["commit"] = git("rev-parse", "HEAD") or None
    info["dirty"] = bool(git("status", "--porcelain", "--untracked-files=no"))
    return info
