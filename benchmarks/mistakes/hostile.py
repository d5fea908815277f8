"""Mistakes in the guards against hostile values, API arguments and library noise: spectra and
integers too large for their arithmetic, OBJ indices past int64, actors a pipeline file would
refuse, errors inside the render observer, VTK's texture mappings and names with control
characters."""
from __future__ import annotations

from benchmarks.mistakes import Mutation

MUTATIONS = [
    Mutation("emission: values near 1e308 not divided by their largest (the normalisation overflows)",
             "pipeline/values/colors.py", "        values = values / values.max()", "        values = values"),
    Mutation("YAML: an integer of more than 4300 digits read unchecked (Python's traceback)",
             "pipeline/config/lines.py", "except (ValueError, OverflowError):\n            raise _TooLarge(node)",
             "except OverflowError:\n            raise _TooLarge(node)"),
    Mutation("YAML: a number too large reported without its field",
             "pipeline/config/lines.py", "exc.path = paths.get(id(exc.node), ())", "exc.path = ()"),
    Mutation("sweep --set: a number too large reported as not a YAML list",
             "pipeline/batch/sweep.py", "if isinstance(exc, RefusedYAML) and exc.path:", "if False:"),
    Mutation("OBJ check: an index past int64 converted (OverflowError)",
             "pipeline/files/obj_checks.py", "np.char.lstrip(given, b\"-\")) > _MAX_DIGITS", "np.char.lstrip(given, b\"-\")) > 10**6"),
    Mutation("apply_material: an actor of NaN points shaded (a blank picture)",
             "pipeline/plotting/actors.py", "    if data is None or not data.GetNumberOfPoints():", "    if True:"),
    Mutation("render observer: an error escapes to VTK (a traceback, the script goes on)",
             "pipeline/shaders/binding.py", "except Exception as exc:  # VTK would print", "except KeyError as exc:  # VTK would print"),
    Mutation("set_uniforms: a value float32 cannot hold set on the GPU",
             "pipeline/shaders/binding.py", "<= FLOAT32_MAX):", "<= np.inf):"),
    Mutation("glsl_float: NaN written as a literal (the shader fails to compile)",
             "pipeline/shaders/snippets.py", "if not abs(float(x)) <= float(np.finfo(np.float32).max):", "if False:"),
    Mutation("to_frame: a direction scaled to zero divided by its length (NaN uniforms)",
             "pipeline/lights/base.py", "if not 0 < length < np.inf:", "if False:"),
    Mutation("show_edges switched: recomposed under the renderer's lights (a light no type reads raises)",
             "pipeline/plotting/follow.py", "binding.install(self._with_edges_now())",
             "binding.install(self.shading.compose(self.shading.lights(renderer)))"),
    Mutation("gooch on a grid actor: edges of the grid itself (AttributeError)",
             "pipeline/plotting/edge_lines.py", "surface = mesh if isinstance(mesh, pv.PolyData) else outer_surface(mesh)",
             "surface = mesh"),
    Mutation("add_mesh: a MultiBlock not combined (refused)",
             "pipeline/plotting/material.py", "    if isinstance(mesh, vtkMultiBlockDataSet):", "    if False:"),
    Mutation("texture_map: a cylinder axis of 1e-170 handed to VTK (Bad cylinder axis on stderr)",
             "filters/texture_map.py", "if not length >= SHORTEST_TEXTURE_AXIS:", "if not length >= 0:"),
    Mutation("printable: control characters drawn as they are (matplotlib's glyph warnings)",
             "pipeline/values/printable.py", "ch if ch.isprintable() else repr(ch)[1:-1]", "ch"),
    Mutation("lights changed later: the problem raised from the render callback (a traceback, a stale image)",
             "pipeline/plotting/follow.py", "            except PipelineError as exc:  # a light set later",
             "            except KeyError as exc:  # a light set later"),
]

COVERAGE = {
    "pipeline/values/colors.py": ["tests/test_hostile_numbers.py", "tests/test_colors.py", "tests/test_spectral.py"],
    "pipeline/config/lines.py": ["tests/test_hostile_numbers.py", "tests/test_config_errors.py"],
    "pipeline/batch/sweep.py": ["tests/test_hostile_numbers.py", "tests/test_sweep.py"],
    "pipeline/files/obj_checks.py": ["tests/test_hostile_numbers.py", "tests/test_hostile_files.py"],
    "pipeline/plotting/actors.py": ["tests/test_hostile_api.py", "tests/test_hostile_input.py"],
    "pipeline/shaders/binding.py": ["tests/test_hostile_numbers.py", "tests/test_hostile_api.py"],
    "pipeline/shaders/snippets.py": ["tests/test_hostile_numbers.py"],
    "pipeline/lights/base.py": ["tests/test_hostile_api.py", "tests/test_light_registry.py"],
    "pipeline/plotting/follow.py": ["tests/test_hostile_api.py", "tests/test_plotter_lights.py"],
    "pipeline/plotting/edge_lines.py": ["tests/test_hostile_api.py", "tests/test_gooch_figures.py"],
    "pipeline/plotting/material.py": ["tests/test_hostile_api.py", "tests/test_pyvista_api.py"],
    "filters/texture_map.py": ["tests/test_quiet_noise.py", "tests/test_textures.py"],
    "pipeline/values/printable.py": ["tests/test_quiet_noise.py"],
}
