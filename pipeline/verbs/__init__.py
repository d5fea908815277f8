"""The verbs of the ``shadepipe`` command, one module each, in :data:`VERBS`.

A verb module holds ``HELP`` (its line in ``shadepipe --help``) and ``DESCRIPTION`` (its help
page's paragraph, or None), ``add_arguments(parser)``, ``plan(args)`` (a :class:`~pipeline.verbs.planned.Plan`:
every file the verb will write, checked by :func:`~pipeline.verbs.planned.prepare` before any
work starts) and ``run(args, plan)`` (the work; its exit status). :mod:`~pipeline.verbs.planned`
holds that one check and the writer, :mod:`~pipeline.verbs.arguments` the argument types
several verbs take, :mod:`~pipeline.verbs.many_scenes` what batch and sweep share,
:mod:`~pipeline.verbs.quick_look` the scene render and init make of a data file.

A new verb is one module here and one line in :data:`VERBS` (whose order is the command's).

May import: pipeline.errors, pipeline.files, pipeline.config, pipeline.scene, pipeline.analysis, pipeline.batch.
"""
from __future__ import annotations

from types import ModuleType

from pipeline.verbs import batch, compare, init, lobe, render, schema, sweep, tune, validate

#: Every verb by its name on the command line.
VERBS: dict[str, ModuleType] = {
    "render": render,
    "init": init,
    "validate": validate,
    "schema": schema,
    "compare": compare,
    "tune": tune,
    "batch": batch,
    "sweep": sweep,
    "lobe": lobe,
}
