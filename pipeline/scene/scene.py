"""A loaded scene: meshes ready to shade, and the renders made from them (docs/python.md)."""
from __future__ import annotations

import operator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pyvista as pv
from vtkmodules.vtkRenderingCore import vtkPolyDataMapper

from pipeline.config import LoadedConfig, load_config
from pipeline.config.schema import (
    MAX_PIXELS,
    PAPER_KEY_LIGHT,
    ObjectConfig,
    PipelineConfig,
)
from pipeline.errors import PipelineError, Problem, short
from pipeline.lighting import get_model
from pipeline.lights import Light
from pipeline.lights.base import light_color
from pipeline.lights.vtk_lights import scene_vtk_lights
from pipeline.vtk_side.gl_checks import FRAME_LOST, GL_ERROR_NAMES, gl_errors, gl_limits
from pipeline.vtk_side.pixels import covered_pixels, window_pixels
from pipeline.scene.camera import Camera, apply_camera, fit_camera
from pipeline.scene.scalar_bar import add_scalar_bar
from pipeline.scene.annotations import add_text
from pipeline.scene.edges import SURFACE_OFFSET, edge_actors
from pipeline.scene.mesh import (
    FilterError,
    MaterialInputError,
    TransformError,
    shading_mesh,
)
from pipeline.scene.sources import SourceError, load_source
from pipeline.scene.work import read_mesh_files
from pipeline.scene.transforms import is_identity, object_matrix
from pipeline.shaders.binding import ShaderBinding, compile_errors_raised
from pipeline.shaders.compose import compose
from pipeline.shaders.composed import ComposedShader
from pipeline.detail.inputs import SurfaceInputs, declared_inputs
from pipeline.detail.kind import SurfaceInputError
from pipeline.values.colormap import ColorMap
from pipeline.values.colors import TRANSPARENT
from pipeline.values.spectra import Bands


@dataclass
class SceneObject:
    """One object of a scene: its config, its world-space mesh, the lights that reach it and its
    surface stage (made once, read by the mesh preparation, the composer and the references)."""

    index: int
    config: ObjectConfig
    mesh: pv.PolyData
    lights: list[Light]
    matrix: np.ndarray  # object-to-world, already applied to ``mesh``
    #: The material's colormap, when it colours the surface by an array, fitted to the mesh (its
    #: range before flat's averaging, N with categories: :func:`~pipeline.values.colormap.fitted`).
    color_map: ColorMap | None = None
    inputs: SurfaceInputs = SurfaceInputs()  # the surface stage: texture, normal or bump map, ...

    @property
    def label(self) -> str:
        return self.config.name or f"objects[{self.index}]"

    @property
    def scalar_range(self) -> tuple[float, float] | None:
        """The colormap's range, as fitted."""
        return None if self.color_map is None else self.color_map.range


class Scene:
    """A validated pipeline file with its meshes loaded, cleaned and transformed."""

    def __init__(self, loaded: LoadedConfig, objects: list[SceneObject]):
        self.loaded = loaded
        self.config = loaded.config
        self.objects = objects

    # -- building ---------------------------------------------------------------------------

    @property
    def color_space(self) -> str:
        return self.config.render.color_space

    def size(self, size: tuple[int, int] | None = None) -> tuple[int, int]:
        """``size`` (width, height) checked, or the file's ``render.size``."""
        if size is None:
            return tuple(self.config.render.size)
        try:
            w, h = (operator.index(c) for c in size)
        except (TypeError, ValueError):
            w = h = 0
        if isinstance(size, (str, bytes)) or not (0 < w <= MAX_PIXELS and 0 < h <= MAX_PIXELS):
            message = f"expected (width, height) in pixels, each 1..{MAX_PIXELS}, got {short(size)}"
            raise PipelineError([Problem("Scene", "size", message)])
        return w, h

    def bounds(self) -> np.ndarray:
        b = np.array([obj.mesh.bounds for obj in self.objects], dtype=np.float64)
        return np.array([b[:, 0].min(), b[:, 1].max(), b[:, 2].min(), b[:, 3].max(), b[:, 4].min(), b[:, 5].max()])

    def camera(self, size: tuple[int, int] | None = None) -> Camera:
        w, h = self.size(size)
        try:
            return fit_camera(self.config.camera, self.bounds(), w / h)
        except ValueError as exc:
            raise PipelineError([self.loaded.problem(("camera",), str(exc))]) from None

    @property
    def bands(self) -> Bands | None:
        """The spectral bands of ``render.spectral``, or None for an RGB render."""
        spectral = self.config.render.spectral
        return None if spectral is None else Bands(spectral.bands, *spectral.range)

    def ambient_rgb(self, color_space=None) -> np.ndarray:
        """The ambient light's colour × intensity in the shading colour space (or a band group)."""
        a = self.config.ambient
        return a.intensity * light_color(a.color, color_space or self.color_space)

    def shader(self, obj: SceneObject) -> ComposedShader:
        """The composed shader of one object (what :meth:`plotter` installs on its actor)."""
        c = obj.config
        point_colors = obj.color_map is not None and obj.color_map.array in obj.mesh.point_data
        return compose(c.material, obj.lights, self.config.ambient, c.two_sided, self.color_space, c.interpolation,
                       c.interpolation_space, obj.matrix, viewer=self.config.camera.viewer, spectral=self.bands,
                       point_colors=point_colors, inputs=obj.inputs)

    def plotter(self, size: tuple[int, int] | None = None, off_screen: bool = True, into: pv.Plotter | None = None) -> pv.Plotter:
        """A ``pyvista.Plotter`` holding the scene, rendered once, ready to show or screenshot
        (``off_screen=False`` for an interactive window where there is a display). ``into``: an
        empty plotter to fill instead (a batch keeps one window and its shaders), resized to the
        scene's size (``size``, else ``render.size``)."""
        w, h = self.size(size)
        pl = into if into is not None else pv.Plotter(off_screen=off_screen, window_size=(w, h), lighting=None)
        if tuple(pl.window_size) != (w, h):
            pl.window_size = (w, h)
        pl.ren_win.SetMultiSamples(self.config.render.samples)
        pl.set_background(self.config.render.background.written)
        transparent = self.config.render.background is TRANSPARENT
        if transparent:  # alpha 0 where nothing is drawn
            pl.ren_win.SetAlphaBitPlanes(1)
        pl.renderer.SetBackgroundAlpha(0.0 if transparent else 1.0)  # a kept window may have been transparent
        # The scene's lights as VTK lights: meshes a user adds are lit by them too (our shaders
        # replace VTK's lighting), and VTK passes normals and view positions to the shaders only
        # when the renderer has a light on (hence one of intensity 0 when the scene has none).
        for light in scene_vtk_lights(self.config.lights, self.camera((w, h))):
            pl.renderer.AddLight(light)
        for obj in self.objects:
            mapper = vtkPolyDataMapper()
            mapper.SetInputData(obj.mesh)
            mapper.ScalarVisibilityOff()
            shader = self.shader(obj)
            if obj.color_map is not None:  # mapped where the shader reads the colours
                map_colors(mapper, obj.color_map, obj.mesh, interpolate_before_map=shader.mapped_colors == "fragment")
                if obj.color_map.scalar_bar:
                    add_scalar_bar(pl, obj.color_map, mapper)
            actor = pv.Actor(mapper=mapper)
            actor.prop.interpolation = "phong"  # VTK passes normals to the vertex shader only when smooth
            # Unnamed: PyVista then checks no name against its actor dictionary (a named add
            # costs time that grows with the number of actors already there).
            pl.add_actor(actor, reset_camera=False)
            ShaderBinding(actor, shader).attach(pl.renderer)
            if obj.config.edges.silhouette or obj.config.edges.crease:
                # push the surface back by its depth slope, so edge lines lying on it (steepest
                # at silhouettes) win the depth test
                mapper.SetRelativeCoincidentTopologyPolygonOffsetParameters(*SURFACE_OFFSET)
            for edge_actor in edge_actors(obj.config, obj.mesh, pl.renderer.GetActiveCamera()):
                pl.add_actor(edge_actor, reset_camera=False)
        apply_camera(pl, self.camera((w, h)))
        add_text(pl, self.config, [(obj.config.label, obj.mesh.bounds) for obj in self.objects])
        # Keep the whole scene between the clipping planes however the camera is moved later.
        pl.renderer.AddObserver("StartEvent", lambda ren, _event: ren.ResetCameraClippingRange())
        gl_errors()  # earlier flags are not this frame's
        try:
            with compile_errors_raised():
                pl.ren_win.Render()
            self._check_frame_drawn(pl, (w, h))
            self._check_objects_seen(pl, (w, h))
        except BaseException:
            pl.close()
            raise
        return pl

    def _check_frame_drawn(self, pl: pv.Plotter, size: tuple[int, int]) -> None:
        """Refuse a frame the driver could not allocate: it would read back all black."""
        lost = gl_errors() & FRAME_LOST
        if not lost:
            return
        limits = ", ".join(f"{k} {v}" for k, v in gl_limits(pl.ren_win).items())
        samples = self.config.render.samples
        what = f"{size[0]}x{size[1]} pixels" + (f" with {samples} samples" if samples else "")
        path = ("render", "samples") if samples else ("render", "size")
        fix = "lower render.samples (0 = off) or the size" if samples else "render a smaller size"
        reason = ", ".join(GL_ERROR_NAMES.get(c, hex(c)) for c in sorted(lost))
        raise PipelineError([self.loaded.problem(path, f"the GL cannot draw a frame of {what} ({reason}; {limits}): {fix}")])

    def _check_objects_seen(self, pl: pv.Plotter, size: tuple[int, int]) -> None:
        """Refuse a frame of background only under the fitted camera: the objects are in view, so
        they are too thin to cover a pixel (a far point stretching the bounds makes the rest tiny)."""
        if self.config.camera.position is not None or covered_pixels(pl.ren_win):
            return
        raise PipelineError([self.loaded.problem(("objects",), (
            f"nothing covers a pixel of the {size[0]}x{size[1]} frame: the fitted camera frames the objects' bounds, "
            "and at that size they are too thin to be seen; render larger, or give camera.position"))])

    def render(self, size: tuple[int, int] | None = None, into: pv.Plotter | None = None) -> np.ndarray:
        """Render off-screen; the ``(H, W, 3)`` uint8 image (``(H, W, 4)`` RGBA with a transparent
        background), the same pixels as the CLI's PNG. ``into``: see :meth:`plotter` (left open
        for the next scene)."""
        pl = self.plotter(size, into=into)  # already rendered, its shaders checked
        try:
            image = window_pixels(pl.ren_win, alpha=self.config.render.background is TRANSPARENT)
            w, h = self.size(size)
            if image.shape[:2] != (h, w):  # a window that would not take the size (an on-screen one)
                got = f"{image.shape[1]}x{image.shape[0]}"
                raise PipelineError([Problem("Scene.render", "into", f"the plotter's window gives {got} pixels, "
                                             f"not the {w}x{h} asked; pass an off-screen plotter or none")])
            return image
        finally:
            if into is None:
                pl.close()


def load(spec: str | Path | dict | LoadedConfig) -> Scene:
    """Load a pipeline file (path), mapping or validated config into a :class:`Scene`; raise :class:`PipelineError`."""
    loaded = spec if isinstance(spec, LoadedConfig) else load_config(spec)
    cfg = loaded.config
    files, refused = read_mesh_files(loaded)  # before any filter runs: their sizes join the scene's work
    problems = list(refused)
    objects = []
    for i, obj_cfg in enumerate(cfg.objects):
        if i in files and files[i] is None:
            continue
        inputs = declared_inputs(obj_cfg.material)
        try:
            mesh, color_map = build_mesh(obj_cfg, loaded.base_dir, inputs, files.get(i))
        except SourceError as exc:
            problems.append((i, loaded.problem(("objects", i, "source"), str(exc))))
            continue
        except TransformError as exc:
            problems.append((i, loaded.problem(("objects", i, "transform"), str(exc))))
            continue
        except FilterError as exc:
            problems.append((i, loaded.problem(("objects", i, "filters", exc.index, exc.name), str(exc))))
            continue
        except MaterialInputError as exc:
            problems.append((i, loaded.problem(("objects", i, "material", exc.field), str(exc))))
            continue
        except MemoryError:  # NumPy's arrays of a mesh too big for this machine (or its address-space cap)
            problems.append((i, loaded.problem(("objects", i), "ran out of memory preparing this object's mesh "
                                                "(its source, filters and interpolation); use a coarser mesh or resolution")))
            continue
        try:
            inputs.check(get_model(obj_cfg.material.model), obj_cfg.material, obj_cfg.interpolation, cfg.render.color_space)
        except SurfaceInputError as exc:
            problems.append((i, loaded.problem(("objects", i, "material", exc.field), str(exc))))
            continue
        linked = object_lights(cfg, obj_cfg)
        if get_model(obj_cfg.material.model).lights == "key" and not linked:
            where = ("objects", i, "lights") if obj_cfg.lights is not None else ("objects", i, "material", "model")
            message = f"{obj_cfg.material.model} shades from a key light (the first linked light), and no light reaches this object"
            problems.append((i, loaded.problem(where, message)))
            continue
        objects.append(SceneObject(i, obj_cfg, mesh, linked, object_matrix(obj_cfg.transform), color_map, inputs))
    if problems:
        raise PipelineError([p for _, p in sorted(problems, key=lambda ip: ip[0])])  # in object order
    return Scene(loaded, objects)


def object_lights(cfg: PipelineConfig, obj: ObjectConfig) -> list[Light]:
    """The lights that reach ``obj`` (:func:`linked_lights`), key light first; in a file that
    names no ``lights``, a gooch or gooch_metal object that links none gets the paper's key
    light (Gooch et al. 1998: perpendicular to the gaze, from up and to the right) instead of the headlight."""
    if "lights" not in cfg.model_fields_set and obj.lights is None and get_model(obj.material.model).lights == "key":
        return [PAPER_KEY_LIGHT]
    return linked_lights(cfg.lights, obj.lights)


def linked_lights(lights: list[Light], names: list[str] | None) -> list[Light]:
    """The lights that reach an object: all of them in file order, or those it names in its
    own order (so its first is its key light)."""
    if names is None:
        return list(lights)
    by_name = {light.name: light for light in lights if light.name is not None}
    return [by_name[name] for name in names]


def build_mesh(obj: ObjectConfig, base_dir: Path, inputs: SurfaceInputs,
               data: pv.DataSet | None = None) -> tuple[pv.PolyData, ColorMap | None]:
    """The object's source (``data``, else loaded) made the mesh its shader and its surface stage
    ``inputs`` read, in world space (:func:`~pipeline.scene.mesh.shading_mesh`); with its fitted
    colormap, if any."""
    matrix = None if is_identity(obj.transform) else object_matrix(obj.transform)
    data = load_source(obj.source, base_dir) if data is None else data
    return shading_mesh(data, obj.filters, obj.material, obj.interpolation, matrix, inputs)


def map_colors(mapper: vtkPolyDataMapper, cmap: ColorMap, mesh: pv.PolyData, interpolate_before_map: bool) -> None:
    """Let VTK map the array through the (fitted) colormap: a colour texture interpolated per
    fragment (the scalar interpolated before mapping), or per-vertex colours for the vertex stage."""
    scalar_range = cmap.range
    mapper.ScalarVisibilityOn()
    if cmap.array in mesh.point_data:
        mapper.SetScalarModeToUsePointFieldData()
    else:
        mapper.SetScalarModeToUseCellFieldData()
    mapper.SelectColorArray(cmap.array)
    mapper.SetLookupTable(cmap.lookup_table(scalar_range))
    mapper.SetScalarRange(*scalar_range)
    mapper.SetUseLookupTableScalarRange(True)
    mapper.SetColorModeToMapScalars()
    mapper.SetInterpolateScalarsBeforeMapping(interpolate_before_map)
