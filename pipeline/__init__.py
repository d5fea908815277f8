"""shadepipe: classic local illumination through VTK shader replacements, off-screen.

Public API: :func:`load` → :class:`Scene` (``render()``, ``plotter()``);
:func:`apply_material` / :func:`remove_material` for any PyVista/VTK actor, :func:`add_mesh`
for a PyVista plotter, :func:`render_many` for many scenes at once, and :func:`tune` for the
cheapest settings of a scene within an error budget.
"""
import os as _os

# Choose VTK's EGL window before VTK is first imported: otherwise the wheel tries X first and
# prints "bad X server connection" without a display (VTK 9.7's wheel). Pixels are identical.
if not _os.environ.get("DISPLAY"):
    _os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

from pipeline.batch.pool import render_many  # noqa: E402
from pipeline.errors import PipelineError, Problem, ShaderCompileError  # noqa: E402
from pipeline.plotting.material import add_mesh, apply_material, remove_material  # noqa: E402
from pipeline.scene.scene import Scene, load  # noqa: E402



def tune(spec, max_error: float, metric: str = "p95"):
    """The tuned :class:`Scene` of ``spec`` (a Scene, path, mapping or loaded config) and the
    measured table (``result.table()`` prints it): per object the cheapest settings whose
    render stays within ``max_error`` ΔE00 (``metric``: p95, mean or max) of the scene's truth.
    See :mod:`pipeline.analysis.tune` for the search. Raises :class:`PipelineError` for an
    impossible budget, naming the object and its best error."""
    from pipeline.analysis.tune import tune as tune_scene  # the measuring code loads only when used

    return tune_scene(spec, max_error, metric)


__all__ = [
    "PipelineError", "Problem", "Scene", "ShaderCompileError", "add_mesh", "apply_material", "load", "remove_material",
    "render_many", "tune",
]
