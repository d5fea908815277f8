"""shadepipe materials in ordinary PyVista/VTK plotting code (SPEC §5): :func:`apply_material`,
:func:`remove_material` and the one-call :func:`add_mesh`."""
from __future__ import annotations

import warnings
from dataclasses import dataclass, field, replace

import numpy as np
import pyvista as pv
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkRenderingCore import vtkActor, vtkLight, vtkMapper, vtkRenderer

from pipeline.config import load_config
from pipeline.errors import PipelineError, Problem, ShaderCompileError
from pipeline.lighting import get_model
from pipeline.plotting.actor_texture import actor_texture, add_uv_array
from pipeline.plotting.actors import (
    ADDED_NORMALS,
    add_point_normals,
    cell_scalars,
    check_draws_surfaces,
    ensure_normals_passed,
    has_scalars,
    mesh_of,
    set_per_vertex_interpolation,
    use_poly_data_mapper,
)
from pipeline.vtk_side.vtk_lights import brightest_first, lights_layout, renderer_lights
from pipeline.scene.edges import SURFACE_OFFSET, edge_actors
from pipeline.scene.mesh import (
    FilterError,
    MaterialInputError,
    shading_mesh,
    with_tangent_field,
)
from pipeline.scene.scene import object_lights
from pipeline.scene.sources import SourceError
from pipeline.shaders.binding import FEATURE, ShaderBinding, compile_errors_raised
from pipeline.shaders.compose import compose, handed_lights
from pipeline.shaders.composed import CENTROID, TANGENT, UV
from pipeline.detail.kind import SurfaceInputError
from pipeline.values.colors import BLACK, WHITE

_SOURCE = "apply_material"
#: What a key-light model's actor is drawn with while the renderer has no light on.
DARK = get_model("unlit").Params(model="unlit", color=BLACK)
NO_EDGES = {"silhouette": False, "crease": False}


@dataclass
class _Applied:
    """What :func:`apply_material` changed on an actor, so :func:`remove_material` can undo it."""

    binding: ShaderBinding
    renderer: vtkRenderer | None = None
    mapper: vtkMapper | None = None  # the actor's own mapper, when it was swapped
    tangent_source: vtkPolyData | None = None  # the mesh a Tangent array was added to
    uv_source: vtkPolyData | None = None  # the mesh a UV array was added to (the actor's own texture)
    added_lights: list[vtkLight] = field(default_factory=list)  # zero-intensity lights that keep normals flowing
    added_actors: list[vtkActor] = field(default_factory=list)  # edge lines add_mesh drew for the actor
    shown: bool = False  # the renderer has drawn the actor (a later render without it removes the material)
    interpolated_scalars: bool = False  # the mapper interpolated scalars before mapping (Gouraud turned it off)
    vtk_interpolation: int | None = None  # the property's own interpolation (VTK_FLAT, ...), set back on removal
    normals_source: vtkPolyData | None = None  # the mesh point normals were added to (Gouraud on a mesh without)


def apply_material(
    actor: vtkActor,
    material: dict,
    *,
    lights: list[dict] | None = None,
    ambient: dict | None = None,
    renderer: vtkRenderer | pv.Plotter | None = None,
    color_space: str = "linear",
    two_sided: bool = False,
    interpolation: str = "phong",
    edges: dict | None = None,
    interpolation_space: str = "perspective",
) -> ShaderBinding:
    """Shade ``actor`` with a shadepipe ``material`` (a pipeline file's ``material:`` mapping).

    An actor that shows scalars (``add_mesh(..., scalars=...)``) keeps its colours: the colours
    its own lookup table and range map become ``C_d``.

    Without ``lights``, the actor is lit by ``renderer``'s own lights (``pyvista.Light`` /
    ``vtkLight``; see :mod:`pipeline.vtk_side.vtk_lights` for how they map), re-read at every
    render, so lights the user moves, recolours or switches still count; a model that shades from
    a key light (gooch, gooch_metal) takes the brightest switched-on one (intensity × luminance;
    of equal ones the first). Without ``renderer`` either, as a pipeline file without ``lights``:
    one camera-frame headlight, or for gooch and gooch_metal the paper's key light (directional,
    camera frame, direction ``[-1, -1, 0]``). ``lights`` and ``ambient`` are written as in a
    pipeline file; world-frame lights need ``renderer`` (a ``vtkRenderer`` or
    ``pyvista.Plotter``), whose camera moves them into view space every frame.

    ``interpolation`` is ``phong`` (per pixel), ``gouraud`` (per vertex) or ``flat`` (faces
    exploded by :func:`filters.explode_faces`, as :func:`add_mesh` does), whether the actor was
    added with ``smooth_shading`` or not. ``phong`` lights each pixel with the normal VTK hands
    the shader, as VTK's own lighting does: interpolated point normals on a smooth-shaded actor,
    the face's normal on a flat one (PyVista's default). For ``gouraud`` and ``flat`` a flat
    actor's property is set to Gouraud (VTK hands the vertex shader normals only then), and for
    ``gouraud`` a mesh without point normals gets them (unit face normals averaged at each
    point, an ``sp_Normals`` array); :func:`remove_material` undoes both.
    ``interpolation_space`` is a pipeline file's: ``perspective`` (the default) or ``screen``,
    which interpolates normals, positions, texture coordinates and the actor's mapped colours
    linearly on the screen; it reads the normals in the vertex shader, so there ``phong`` too
    sets a flat actor to Gouraud (its point normals, added when it has none). A second call replaces the first. When the actor is in an off-screen
    (or already shown) ``renderer``, the window renders once here, so a shader that fails to
    compile raises :class:`~pipeline.errors.ShaderCompileError` here and leaves the actor as it
    was. Invalid values raise :class:`~pipeline.errors.PipelineError` naming the field (Gouraud
    shading of an actor coloured by a cell array is one: it has no colour per vertex).

    ``edges`` is a pipeline file's ``edges:`` mapping: gooch and gooch_metal draw silhouettes and
    creases unless it says otherwise, as line actors added to ``renderer`` (from the actor's mesh
    in its own coordinates: give the actor no transform of its own).

    PyVista's ``show_edges`` stays drawn, in its ``edge_color``, and follows the property when
    it is switched later. Removing the actor from the renderer removes the material at the next
    render, with what shadepipe added for it (edge lines of :func:`add_mesh`, a zero-intensity
    light). A model that shades from a key light (gooch, gooch_metal) with every light of the
    renderer switched off is drawn black, as VTK draws a scene without lights, with a
    ``RuntimeWarning``, until a light is on again.
    """
    check_draws_surfaces(actor)
    remove_material(actor)
    if interpolation not in ("phong", "gouraud", "flat"):
        raise _error("interpolation", f"expected 'phong', 'gouraud' or 'flat', got {interpolation!r}")
    if interpolation_space not in ("perspective", "screen"):
        raise _error("interpolation_space", f"expected 'perspective' or 'screen', got {interpolation_space!r}")
    given = {"material": material, "two_sided": two_sided} | ({"edges": edges} if edges is not None else {})
    cfg = _config(given, lights, ambient, color_space)
    if isinstance(renderer, pv.Plotter):
        renderer = renderer.renderer
    if renderer is None and any(light.frame == "world" for light in cfg.lights):
        raise _error("lights", "world-frame lights need renderer= (the plotter or vtkRenderer that shows the actor)")
    obj = cfg.objects[0]
    model = get_model(obj.material.model)
    own_lights = lights is None and renderer is not None
    own = lambda ren: brightest_first(renderer_lights(ren)) if model.lights == "key" else renderer_lights(ren)  # noqa: E731
    given_lights = object_lights(cfg, obj)  # the lights= given, or a file's default (the paper's key light for gooch)
    scene_lights = own(renderer) if own_lights else given_lights

    shows_scalars = bool(actor.GetMapper().GetScalarVisibility()) and has_scalars(actor.GetMapper())
    cell_array = cell_scalars(actor.GetMapper()) if shows_scalars else None
    shows_edges = lambda: bool(actor.GetProperty().GetEdgeVisibility())  # noqa: E731  (PyVista's show_edges)
    if cell_array is not None and interpolation == "gouraud":
        message = (f"gouraud colours and lights at the vertices, and the actor's scalars {cell_array!r} are a cell array "
                   "(one colour per face): use interpolation 'phong' or 'flat', or point scalars")
        raise _error("interpolation", message)

    try:
        texture = actor_texture(actor)  # PyVista's add_mesh(texture=...): the surface stage's C_d
    except ValueError as exc:
        raise _error("actor", str(exc)) from None
    material = obj.material
    if texture is not None and "color" in type(material).model_fields and "color" not in material.model_fields_set:
        material = material.model_copy(update={"color": WHITE})  # the texture as it is (SPEC §3c), as under texture:

    # VTK looks point scalars up in its colour texture at interpolated coordinates (PyVista's
    # interpolate_before_map): screen space must interpolate those too
    point_colors = shows_scalars and cell_array is None and bool(actor.GetMapper().GetInterpolateScalarsBeforeMapping())

    def shader_for(lights_now):
        try:
            return compose(material, lights_now, cfg.ambient, two_sided, color_space, interpolation,
                           interpolation_space, mapped_colors=shows_scalars, edges=shows_edges(), point_colors=point_colors,
                           texture=texture)
        except SurfaceInputError as exc:
            raise _error(f"material.{exc.field}" if texture is None else "actor", str(exc)) from None
        except ValueError as exc:  # e.g. a key-light model and no light
            raise _error("lights", str(exc) + (" (the renderer has no light on)" if own_lights else "")) from None

    shader = shader_for(scene_lights)
    if shader.textures and renderer is None:
        raise _error("renderer", f"{obj.material.model} needs renderer= to upload its table")
    if interpolation == "flat" and not mesh_of(actor).GetPointData().HasArray(CENTROID.array):
        message = "flat shading needs exploded faces: filters.explode_faces(mesh), or pipeline.add_mesh(..., interpolation='flat')"
        raise _error("interpolation", message)
    tangent_source = _add_tangent_field(actor, obj.material) if TANGENT in shader.attributes else None
    try:
        uv_source = add_uv_array(actor) if UV in shader.attributes else None
    except ValueError as exc:
        raise _error("actor", str(exc)) from None
    own_mapper = use_poly_data_mapper(actor) if shader.attributes or shader.textures else None
    try:
        binding = ShaderBinding(actor, shader)
    except ValueError as exc:  # PyVista: another feature already replaces one of shadepipe's tags
        actor.clear_shader_replacements(_feature_name=FEATURE)
        if own_mapper is not None:
            actor.SetMapper(own_mapper)
        if tangent_source is not None:
            tangent_source.GetPointData().RemoveArray(TANGENT.array)
        if uv_source is not None:
            uv_source.GetPointData().RemoveArray(UV.array)
        raise _error("actor", str(exc)) from None
    applied = _Applied(binding, renderer, own_mapper, tangent_source, uv_source)
    vertex_normals = interpolation != "phong" or interpolation_space == "screen"  # read in the vertex shader
    # which VTK hands normals only when the property is not flat; with cell colours VTK's flat
    # program already carries them, and a Gouraud one would drop its per-cell colour declaration
    if vertex_normals and cell_array is None:
        applied.vtk_interpolation = set_per_vertex_interpolation(actor)
    if vertex_normals and interpolation != "flat" and add_point_normals(mesh_of(actor)):
        applied.normals_source = mesh_of(actor)
    mapper = actor.GetMapper()
    if shader.mapped_colors == "vertex" and mapper.GetInterpolateScalarsBeforeMapping():
        mapper.SetInterpolateScalarsBeforeMapping(False)  # the vertex stage shades: VTK's vertex colours
        applied.interpolated_scalars = True
    actor._shadepipe = applied  # what remove_material undoes
    if renderer is None:
        return binding
    applied.added_lights += ensure_normals_passed(renderer)
    add_edge_lines(applied, obj, mesh_of(actor), renderer)

    def follow_lights(ren: vtkRenderer) -> None:
        applied.added_lights += ensure_normals_passed(ren)
        now = own(ren)
        handed = handed_lights(model, now) if now or model.lights != "key" else ()
        if lights_layout(handed) == lights_layout(binding.shader.lights):
            binding.set_lights(handed, color_space)
        elif handed or model.lights != "key":  # another number or kind of light: a new shader
            binding.install(shader_for(now))
        else:  # a key-light model, every light switched off: dark, as VTK draws a scene without lights
            binding.install(compose(DARK, [], cfg.ambient, two_sided, color_space, interpolation, interpolation_space,
                                    edges=shows_edges()))
            warnings.warn(f"apply_material: {model.name} shades from a key light, and the renderer has no light on: "
                          "the actor is drawn black until one is", RuntimeWarning, stacklevel=1)

    def on_render(ren: vtkRenderer) -> None:
        if not ren.HasViewProp(actor):  # removed from the renderer (Plotter.remove_actor): so is the material
            if applied.shown:
                remove_material(actor)
            return
        applied.shown = True
        if binding.shader.edges != shows_edges():  # show_edges switched: VTK's edge uniforms come or go
            binding.install(shader_for(own(ren) if own_lights else given_lights))
        if own_lights:
            follow_lights(ren)

    binding.attach(renderer, on_render)
    window = renderer.GetRenderWindow()
    if renderer.HasViewProp(actor) and window is not None and (window.GetOffScreenRendering() or window.GetMapped()):
        try:
            with compile_errors_raised():
                window.Render()
        except ShaderCompileError:
            remove_material(actor)
            raise
    return binding


def remove_material(actor: vtkActor) -> None:
    """Undo :func:`apply_material` on ``actor``: VTK's own lighting (and mapper) again. No-op otherwise."""
    applied: _Applied | None = getattr(actor, "_shadepipe", None)
    if applied is None:
        return
    binding = applied.binding
    binding.detach()
    binding.remove_replacements()
    if applied.mapper is not None:
        actor.SetMapper(applied.mapper)
    else:
        for attribute in binding.shader.attributes:
            actor.GetMapper().RemoveVertexAttributeMapping(attribute.glsl_name)
    if applied.tangent_source is not None:
        applied.tangent_source.GetPointData().RemoveArray(TANGENT.array)
    if applied.uv_source is not None:
        applied.uv_source.GetPointData().RemoveArray(UV.array)
    if applied.interpolated_scalars:
        actor.GetMapper().SetInterpolateScalarsBeforeMapping(True)
    if applied.vtk_interpolation is not None:
        actor.GetProperty().SetInterpolation(applied.vtk_interpolation)
    if applied.normals_source is not None:
        applied.normals_source.GetPointData().RemoveArray(ADDED_NORMALS)
        applied.normals_source.Modified()
    for light in applied.added_lights:
        applied.renderer.RemoveLight(light)
    for line in applied.added_actors:
        applied.renderer.RemoveActor(line)
    del actor._shadepipe


def add_mesh(
    plotter: pv.Plotter,
    mesh: pv.DataSet,
    material: dict | None = None,
    *,
    filters: list | None = None,
    interpolation: str = "phong",
    lights: list[dict] | None = None,
    ambient: dict | None = None,
    color_space: str = "linear",
    two_sided: bool = False,
    edges: dict | None = None,
    interpolation_space: str = "perspective",
    **add_mesh_kwargs,
) -> pv.Actor:
    """``plotter.add_mesh`` with a shadepipe material; returns the actor as ``Plotter.add_mesh`` does.

    ``filters`` are a pipeline file's ``filters:`` steps (``[{"clean": {}}, {"normals":
    {"crease_angle": 30}}]``), run in order on a copy of ``mesh`` (grids: their outer surface).
    As in a pipeline file, a lit model gets ``normals`` with its defaults when the filters
    left none, and ``interpolation="flat"`` explodes the faces. ``edges`` is a pipeline file's
    ``edges:`` mapping (gooch and gooch_metal draw silhouettes and creases unless it says
    otherwise), drawn as separate line actors added to the plotter. ``material`` defaults to
    ``{"model": "blinn_phong"}``; the other keywords go to :func:`apply_material` (lit by
    the plotter's own lights unless ``lights`` is given), the rest to ``Plotter.add_mesh``.
    """
    material = {"model": "blinn_phong"} if material is None else material
    if interpolation not in ("phong", "gouraud", "flat"):
        raise _error("interpolation", f"expected 'phong', 'gouraud' or 'flat', got {interpolation!r}", "add_mesh")
    given = {"material": material, "filters": filters or []} | ({"edges": edges} if edges is not None else {})
    cfg = _config(given, [], None, color_space, source="add_mesh")
    obj = cfg.objects[0]
    try:
        surface, _ = shading_mesh(pv.wrap(mesh), obj.filters, obj.material, interpolation)
    except FilterError as exc:
        raise _error(f"filters[{exc.index}].{exc.name}", str(exc), "add_mesh") from None
    except SourceError as exc:
        raise _error("mesh", str(exc), "add_mesh") from None
    except MaterialInputError as exc:
        raise _error(f"material.{exc.field}", str(exc), "add_mesh") from None
    if pv.wrap(mesh).active_scalars_name is None:  # arrays the filters added are not colours to map
        surface.point_data.active_scalars_name = None
        surface.cell_data.active_scalars_name = None
    lit = get_model(obj.material.model).lights != "none"
    add_mesh_kwargs.setdefault("smooth_shading", lit)  # VTK hands normals to the vertex shader only then
    actor = plotter.add_mesh(surface, **add_mesh_kwargs)
    try:
        apply_material(actor, material, lights=lights, ambient=ambient, renderer=plotter, color_space=color_space,
                       two_sided=two_sided, interpolation=interpolation, edges=NO_EDGES,  # drawn below, from ``surface``
                       interpolation_space=interpolation_space)
    except PipelineError as exc:  # named by add_mesh's own arguments
        plotter.remove_actor(actor, render=False)
        raise PipelineError([replace(p, source="add_mesh") for p in exc.problems]) from None
    except Exception:
        plotter.remove_actor(actor, render=False)
        raise
    add_edge_lines(actor._shadepipe, obj, surface, plotter.renderer)  # from the filtered mesh, at its crease angle
    return actor


def add_edge_lines(applied: _Applied, obj, mesh, renderer: vtkRenderer) -> None:
    """Draw ``obj.edges`` (silhouettes, creases) of ``mesh`` as line actors in ``renderer``;
    :func:`remove_material`, and removing the actor, remove them too."""
    lines = edge_actors(obj, pv.wrap(mesh), renderer.GetActiveCamera())
    if lines:  # push the surface back by its depth slope, so lines lying on it win the depth test
        applied.binding.actor.GetMapper().SetRelativeCoincidentTopologyPolygonOffsetParameters(*SURFACE_OFFSET)
    for line in lines:
        renderer.AddActor(line)
    applied.added_actors += lines


def _config(obj: dict, lights, ambient, color_space: str, source: str = _SOURCE):
    """The validated one-object pipeline config of these arguments, errors named as arguments."""
    spec: dict = {"objects": [{"source": {"primitive": "sphere"}, **obj}], "render": {"color_space": color_space}}
    if lights is not None:  # else the pipeline file's default: one camera-frame headlight
        spec["lights"] = lights
    if ambient is not None:
        spec["ambient"] = ambient
    try:
        return load_config(spec).config
    except PipelineError as exc:
        raise PipelineError([_rename(p, source) for p in exc.problems]) from None


def _error(path: str, message: str, source: str = _SOURCE) -> PipelineError:
    return PipelineError([Problem(source, path, message)])


def _add_tangent_field(actor: vtkActor, material) -> vtkPolyData:
    """Compute the material's direction field as the ``Tangent`` point array of the actor's own
    mesh; returns that mesh."""
    source = mesh_of(actor)
    mesh = pv.wrap(source)  # a shallow copy: arrays added to it do not reach ``source``
    if not isinstance(mesh, pv.PolyData):
        raise _error("material", "a tangent field from the mesh needs a PolyData actor")
    try:
        tangent = with_tangent_field(mesh, material).point_data[TANGENT.array]
    except MaterialInputError as exc:
        raise _error(f"material.{exc.field}", str(exc)) from None
    array = numpy_to_vtk(np.ascontiguousarray(tangent, dtype=np.float32), deep=True)
    array.SetName(TANGENT.array)
    source.GetPointData().AddArray(array)
    return source


def _rename(problem: Problem, source: str) -> Problem:
    """A problem of the one-object config, named by the argument it came from."""
    path = problem.path.removeprefix("objects[0].").replace("render.color_space", "color_space", 1)
    return replace(problem, source=source, path=path, line=None)
