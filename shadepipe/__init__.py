"""``import shadepipe``, the public entry: the same API as the ``pipeline`` package
(:func:`load` → :class:`Scene`, :func:`apply_material`, :func:`add_mesh`, :func:`render_many`,
:func:`tune`, ...), and ``shadepipe.filters`` the mesh filters. Its code lives in two top-level
packages, ``pipeline`` and ``filters``; a script's own ``pipeline.py`` or ``filters.py`` beside it
would come first on ``sys.path`` and hide them, so this module loads shadepipe's own from where
shadepipe is installed, whatever the script's folder holds (docs/python.md, "Import").

Python keeps one module per name, so after ``import shadepipe`` a script's own ``import
filters`` gives shadepipe's package too: rename your module (``my_filters.py``). Importing your
own ``filters`` or ``pipeline`` first and shadepipe after it is an ``ImportError`` that says so.
"""
from __future__ import annotations

import importlib.util
import sys
from pathlib import Path
from types import ModuleType

#: The folder shadepipe is installed in, which holds its ``pipeline`` and ``filters`` packages.
ROOT = Path(__file__).resolve().parent.parent


def _own(name: str) -> ModuleType:
    """shadepipe's package ``name`` from :data:`ROOT`, imported once; ``ImportError`` when a module of
    that name that is not shadepipe's was imported first."""
    module = sys.modules.get(name)
    if module is not None:
        where = getattr(module, "__file__", None)
        if where is None or Path(where).resolve().parent.parent != ROOT:
            raise ImportError(f"a module named {name!r} ({where or 'built in'}) was imported before shadepipe and is not "
                              f"shadepipe's {name} package: rename your {name}.py (e.g. my_{name}.py), or import "
                              "shadepipe first")
        return module
    spec = importlib.util.spec_from_file_location(name, ROOT / name / "__init__.py",
                                                  submodule_search_locations=[str(ROOT / name)])
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    try:
        spec.loader.exec_module(module)
    except BaseException:
        del sys.modules[name]
        raise
    return module


filters = _own("filters")
pipeline = _own("pipeline")

from pipeline import (  # noqa: E402
    PipelineError, Problem, Scene, ShaderCompileError, add_mesh, apply_material, load, remove_material, render_many, tune,
)

__all__ = [
    "PipelineError", "Problem", "Scene", "ShaderCompileError", "add_mesh", "apply_material", "filters", "load",
    "remove_material", "render_many", "tune",
]
