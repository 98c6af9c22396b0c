"""The wheel holds every package of the three: setuptools finds them all from pyproject.toml."""
import tomllib
from pathlib import Path

from setuptools import find_packages

ROOT = Path(__file__).resolve().parent.parent


def test_every_package_folder_is_found_for_the_wheel():
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())
    include = config["tool"]["setuptools"]["packages"]["find"]["include"]
    found = set(find_packages(str(ROOT), include=include))
    on_disk = {init.parent.relative_to(ROOT).as_posix().replace("/", ".")
               for top in ("tracer", "sdl", "compare") for init in (ROOT / top).rglob("__init__.py")}
    assert on_disk <= found, sorted(on_disk - found)
    assert {"tracer.photons", "tracer.radiosity", "sdl.compiler", "sdl.directives"} <= found
