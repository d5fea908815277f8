"""Warnings about a valid pipeline file that likely does not say what its author meant: one
located line each (``FILE:LINE field.path: ...``), as :class:`FileWarning`; the command line
writes each as that one line on stderr."""
from __future__ import annotations

import warnings

from pipeline.errors import FileWarning, Problem


def ambient_without_light(config, problem) -> Problem | None:
    """A material's ``ambient`` (k_a) set where the file's ambient light has intensity 0: the
    ambient term ``k_a · C_d · ambient.color · ambient.intensity`` is then 0, whatever k_a is.
    The first such object's, naming how many more there are. ``problem``: the file's
    :meth:`~pipeline.config.load.LoadedConfig.problem`."""
    if config.ambient.intensity > 0:
        return None
    where = [i for i, obj in enumerate(config.objects)
             if "ambient" in obj.material.model_fields_set and getattr(obj.material, "ambient", 0) > 0]
    if not where:
        return None
    more = f" (and in {len(where) - 1} more objects)" if len(where) > 1 else ""
    return problem(("objects", where[0], "material", "ambient"),
                   f"has no effect{more}: the scene's ambient light is off (ambient.intensity is 0); "
                   "give the file ambient: {intensity: ...} to light it")


def warn(problem: Problem) -> None:
    """Issue ``problem`` as a :class:`FileWarning` (shown once per distinct line)."""
    warnings.warn(str(problem), FileWarning, stacklevel=2)
