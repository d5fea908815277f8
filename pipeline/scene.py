"""A loaded scene: meshes ready to shade, and the renders made from them (SPEC §5)."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pyvista as pv
from vtkmodules.vtkRenderingCore import vtkLight, vtkPolyDataMapper

import filters
from pipeline.camera import Camera, fit_camera
from pipeline.config import LoadedConfig, load_config
from pipeline.config.schema import ObjectConfig
from pipeline.edges import SURFACE_OFFSET, edge_actors
from pipeline.errors import PipelineError
from pipeline.lighting import get_model
from pipeline.lights import Light
from pipeline.shaders.binding import ShaderBinding, compile_errors_raised
from pipeline.shaders.compose import ComposedShader, compose
from pipeline.sources import SourceError, load_source
from pipeline.transforms import is_identity, object_matrix


@dataclass
class SceneObject:
    """One object of a scene: its config, its world-space mesh and the lights that reach it."""

    index: int
    config: ObjectConfig
    mesh: pv.PolyData
    lights: list[Light]
    matrix: np.ndarray  # object-to-world, already applied to ``mesh``

    @property
    def label(self) -> str:
        return self.config.name or f"objects[{self.index}]"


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
        return tuple(size) if size is not None else tuple(self.config.render.size)

    def bounds(self) -> np.ndarray:
        b = np.array([obj.mesh.bounds for obj in self.objects], dtype=np.float64)
        return np.array([b[:, 0].min(), b[:, 1].max(), b[:, 2].min(), b[:, 3].max(), b[:, 4].min(), b[:, 5].max()])

    def camera(self, size: tuple[int, int] | None = None) -> Camera:
        w, h = self.size(size)
        try:
            return fit_camera(self.config.camera, self.bounds(), w / h)
        except ValueError as exc:
            raise PipelineError([self.loaded.problem(("camera",), str(exc))]) from None

    def ambient_rgb(self) -> np.ndarray:
        a = self.config.ambient
        return a.intensity * a.color.values(self.color_space)

    def shader(self, obj: SceneObject) -> ComposedShader:
        """The composed shader of one object (what :meth:`plotter` installs on its actor)."""
        c = obj.config
        return compose(c.material, obj.lights, self.ambient_rgb(), c.two_sided, self.color_space, c.interpolation,
                       c.interpolation_space, obj.matrix)

    def plotter(self, size: tuple[int, int] | None = None, off_screen: bool = True, into: pv.Plotter | None = None) -> pv.Plotter:
        """A ``pyvista.Plotter`` holding the scene, rendered once, ready to show or screenshot
        (``off_screen=False`` for an interactive window where there is a display). ``into``: an
        empty plotter of this size to fill instead (a batch keeps one window and its shaders)."""
        w, h = self.size(size)
        pl = into if into is not None else pv.Plotter(off_screen=off_screen, window_size=(w, h), lighting=None)
        pl.ren_win.SetMultiSamples(self.config.render.samples)
        pl.set_background(self.config.render.background.written)
        # VTK passes normals and view positions to the fragment shader only when the renderer
        # has a light; this one contributes nothing (our shaders replace VTK's lighting).
        keep_normals = vtkLight()
        keep_normals.SetLightTypeToHeadlight()
        keep_normals.SetIntensity(0.0)
        pl.renderer.AddLight(keep_normals)
        for obj in self.objects:
            mapper = vtkPolyDataMapper()
            mapper.SetInputData(obj.mesh)
            mapper.ScalarVisibilityOff()
            actor = pv.Actor(mapper=mapper)
            actor.prop.interpolation = "phong"  # VTK passes normals to the vertex shader only when smooth
            pl.add_actor(actor, reset_camera=False, name=f"shadepipe-object-{obj.index}")  # names may repeat
            ShaderBinding(actor, self.shader(obj)).attach(pl.renderer)
            if obj.config.edges.silhouette or obj.config.edges.crease:
                # push the surface back by its depth slope, so edge lines lying on it (steepest
                # at silhouettes) win the depth test
                mapper.SetRelativeCoincidentTopologyPolygonOffsetParameters(*SURFACE_OFFSET)
            for edge_actor in edge_actors(obj.config, obj.mesh, pl.renderer.GetActiveCamera()):
                pl.add_actor(edge_actor, reset_camera=False)
        self._set_camera(pl, self.camera((w, h)))
        # Keep the whole scene between the clipping planes however the camera is moved later.
        pl.renderer.AddObserver("StartEvent", lambda ren, _event: ren.ResetCameraClippingRange())
        with compile_errors_raised():
            pl.ren_win.Render()
        return pl

    @staticmethod
    def _set_camera(pl: pv.Plotter, cam: Camera) -> None:
        vcam = pl.renderer.GetActiveCamera()
        vcam.SetPosition(*cam.position)
        vcam.SetFocalPoint(*cam.focal_point)
        vcam.SetViewUp(*cam.view_up)
        vcam.SetViewAngle(cam.view_angle)
        vcam.SetParallelScale(cam.parallel_scale)
        vcam.SetParallelProjection(cam.parallel)
        pl.renderer.camera_set = True
        pl.renderer.ResetCameraClippingRange()

    def render(self, size: tuple[int, int] | None = None, into: pv.Plotter | None = None) -> np.ndarray:
        """Render off-screen; the ``(H, W, 3)`` uint8 image, the same pixels as the CLI's PNG.
        ``into``: see :meth:`plotter` (left open for the next scene)."""
        pl = self.plotter(size, into=into)  # already rendered, its shaders checked
        try:
            return np.ascontiguousarray(pl.screenshot(return_img=True)[..., :3])
        finally:
            if into is None:
                pl.close()


def load(spec: str | Path | dict | LoadedConfig) -> Scene:
    """Load a pipeline file (path), mapping or validated config into a :class:`Scene`; raise :class:`PipelineError`."""
    loaded = spec if isinstance(spec, LoadedConfig) else load_config(spec)
    cfg = loaded.config
    problems = []
    objects = []
    for i, obj_cfg in enumerate(cfg.objects):
        try:
            mesh = build_mesh(obj_cfg, loaded.base_dir)
        except SourceError as exc:
            problems.append(loaded.problem(("objects", i, "source"), str(exc)))
            continue
        except FilterError as exc:
            problems.append(loaded.problem(("objects", i, "filters", exc.index, exc.name), str(exc)))
            continue
        except MaterialInputError as exc:
            problems.append(loaded.problem(("objects", i, "material", exc.field), str(exc)))
            continue
        linked = linked_lights(cfg.lights, obj_cfg.lights)
        if get_model(obj_cfg.material.model).lights == "key" and not linked:
            where = ("objects", i, "lights") if obj_cfg.lights is not None else ("objects", i, "material", "model")
            message = f"{obj_cfg.material.model} shades from a key light (the first linked light), and no light reaches this object"
            problems.append(loaded.problem(where, message))
            continue
        objects.append(SceneObject(i, obj_cfg, mesh, linked, object_matrix(obj_cfg.transform)))
    if problems:
        raise PipelineError(problems)
    return Scene(loaded, objects)


def linked_lights(lights: list[Light], names: list[str] | None) -> list[Light]:
    """The lights that reach an object: all of them in file order, or those it names in its
    own order (so its first is its key light)."""
    if names is None:
        return list(lights)
    by_name = {light.name: light for light in lights if light.name is not None}
    return [by_name[name] for name in names]


class MaterialInputError(ValueError):
    """A material that the object's mesh cannot feed (e.g. a tangent from texture coordinates it lacks)."""

    def __init__(self, field: str, message: str):
        self.field = field
        super().__init__(message)


class FilterError(ValueError):
    """A filter of an object refused its input; knows which ``filters:`` entry it was."""

    def __init__(self, index: int, name: str, message: str):
        self.index, self.name = index, name
        super().__init__(message)


def build_mesh(obj: ObjectConfig, base_dir: Path) -> pv.PolyData:
    """Source → transform (normals by the inverse transpose) → the object's filters → what shading needs.

    Smooth (gouraud, phong) lit objects get vertex normals if their filters left none; flat
    objects get exploded faces carrying face normals and centroids instead.

    Filters run in world space, so ``clean``'s tolerance is in world units and creases are
    judged on the shape the user sees.
    """
    mesh = load_source(obj.source, base_dir)
    if not is_identity(obj.transform):
        mesh = filters.transform(mesh, object_matrix(obj.transform))
    for j, step in enumerate(obj.filters):
        try:
            mesh = getattr(filters, step.name)(mesh, **step.params.model_dump())
        except ValueError as exc:  # the filter refusing its input
            raise FilterError(j, step.name, str(exc)) from None
        if mesh.n_cells == 0:
            raise FilterError(j, step.name, f"{step.name} left no faces (all were degenerate, repeated or merged away)")
    mesh = with_tangent_field(mesh, obj.material)
    if obj.interpolation == "flat":
        return filters.explode_faces(mesh)  # face normals only: no vertex normals needed
    if get_model(obj.material.model).lights != "none" and "Normals" not in mesh.point_data:
        mesh = filters.normals(mesh)
    if "Normals" in mesh.point_data:
        mesh.point_data.active_normals_name = "Normals"
    return mesh


def with_tangent_field(mesh: pv.PolyData, material) -> pv.PolyData:
    """``mesh`` with ``point_data["Tangent"]`` when the material's direction field comes from the
    mesh (texture coordinates, or curvature: from a ``curvature`` filter step, else computed here)."""
    model = get_model(material.model)
    if "tangent" not in model.needs(material):
        return mesh
    field = model.tangent(material)
    name = "axis" if material.model == "gooch_metal" else "tangent"
    if field.kind == "vector":
        return mesh
    if field.kind in ("u", "v"):
        try:
            return filters.texture_tangents(mesh, field.kind)
        except ValueError as exc:
            raise MaterialInputError(name, f"{exc}; give a vector or curvature instead") from None
    if field.kind not in mesh.point_data:
        mesh = filters.curvature(mesh)
    out = mesh.copy(deep=False)
    out.point_data["Tangent"] = np.asarray(mesh.point_data[field.kind], dtype=np.float32)
    return out
