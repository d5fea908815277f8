"""Problems with the arguments of :func:`~pipeline.plotting.material.apply_material` and
:func:`~pipeline.plotting.material.add_mesh`, each named by the function and the argument
(``apply_material interpolation: ...``), as a pipeline file's are by file and field."""
from __future__ import annotations

from pipeline.errors import PipelineError, Problem

#: The name problems of :func:`~pipeline.plotting.material.apply_material` carry.
SOURCE = "apply_material"
INTERPOLATIONS = ("phong", "gouraud", "flat")
INTERPOLATION_SPACES = ("perspective", "screen")


def argument_error(path: str, message: str, source: str = SOURCE) -> PipelineError:
    """A :class:`PipelineError` of one problem at argument ``path``."""
    return PipelineError([Problem(source, path, message)])


def check_interpolation(interpolation: str, source: str = SOURCE) -> None:
    """Refuse an ``interpolation`` other than phong, gouraud or flat."""
    if interpolation not in INTERPOLATIONS:
        raise argument_error("interpolation", f"expected 'phong', 'gouraud' or 'flat', got {interpolation!r}", source)


def check_interpolation_space(interpolation_space: str) -> None:
    """Refuse an ``interpolation_space`` other than perspective or screen."""
    if interpolation_space not in INTERPOLATION_SPACES:
        raise argument_error("interpolation_space", f"expected 'perspective' or 'screen', got {interpolation_space!r}")
