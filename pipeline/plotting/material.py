"""shadepipe materials in ordinary PyVista/VTK plotting code (docs/python.md): :func:`apply_material`,
:func:`remove_material` and the one-call :func:`add_mesh`."""
from __future__ import annotations

from dataclasses import replace

import pyvista as pv
from vtkmodules.vtkCommonDataModel import vtkDataSet, vtkMultiBlockDataSet
from vtkmodules.vtkRenderingCore import VTK_PBR, vtkActor, vtkRenderer

from pipeline.config.material import parse_settings
from pipeline.errors import PipelineError, ShaderCompileError
from pipeline.lighting import get_model
from pipeline.plotting.actor_property import PropertyDefaults, taken_names
from pipeline.plotting.actors import check_actor, check_actor_points, draws_shadows, ensure_normals_passed, mesh_of, warn_shadows
from pipeline.plotting.arguments import SOURCE, argument_error, check_interpolation, check_interpolation_space
from pipeline.plotting.bind import AppliedMaterial, applied_to
from pipeline.plotting.edge_lines import add_edge_lines
from pipeline.plotting.follow import Follower
from pipeline.plotting.impostors import asks_for_impostors, check_impostor_interpolation, drawn_impostor
from pipeline.plotting.shading import ActorShading
from pipeline.scene.mesh import FilterError, MaterialInputError, shading_mesh
from pipeline.scene.sources import SourceError
from pipeline.shaders.binding import ShaderBinding, compile_errors_raised

NO_EDGES = {"silhouette": False, "crease": False}


def apply_material(
    actor: vtkActor,
    material: dict,
    *,
    lights: list[dict] | None = None,
    ambient: dict | None = None,
    renderer: vtkRenderer | pv.Plotter | None = None,
    color_space: str = "linear",
    two_sided: bool = True,
    interpolation: str = "phong",
    edges: dict | None = None,
    interpolation_space: str = "perspective",
) -> ShaderBinding:
    """Shade ``actor`` with a shadepipe ``material`` (a pipeline file's ``material:`` mapping).

    An actor that shows scalars (``add_mesh(..., scalars=...)``) keeps its colours: the colours
    its own lookup table and range map become ``C_d``.

    Without ``lights``, the actor is lit by ``renderer``'s own lights (``pyvista.Light`` /
    ``vtkLight``; see :mod:`pipeline.lights.vtk_lights` for how they map), re-read at every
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
    ``RuntimeWarning``, until a light is on again. VTK gives an actor with lighting off
    (``lighting=False``) no normals: it takes ``unlit`` only, any other model is a
    :class:`~pipeline.errors.PipelineError` naming ``lighting=False``, and switching lighting off
    later removes the material at the next render, with a ``RuntimeWarning`` (VTK draws it unlit).
    Points drawn as spheres (``render_points_as_spheres=True``) and lines drawn as tubes
    (``render_lines_as_tubes=True``) are shaded by the normals of VTK's impostors; plain points and
    lines are a :class:`~pipeline.errors.PipelineError` saying what to set ("Points and lines").
    An actor whose points are not all finite, or that is less than 1e-15 across, is a
    :class:`~pipeline.errors.PipelineError` naming ``actor``, as a pipeline file's mesh is (VTK
    would draw a blank picture). An error met while following the actor at a render is one
    ``RuntimeWarning`` naming the actor, and the last good shader stays.
    Shadows (PyVista's ``enable_shadows``) are beyond local illumination: the actor is shaded
    without them, with a ``RuntimeWarning`` naming it, at the call or at the first render after
    they are switched on.
    The fields a material leaves out come from the actor's property (its colour, ambient, diffuse,
    specular, specular power and colour: the table under "The actor's property"), and follow it.
    """
    check_actor(actor)
    impostor = drawn_impostor(actor)
    check_actor_points(actor, impostor)
    remove_material(actor)
    check_interpolation(interpolation)
    check_interpolation_space(interpolation_space)
    check_impostor_interpolation(impostor, interpolation, interpolation_space)
    given = {"material": material, "two_sided": two_sided, "color_space": color_space}
    given |= _given(lights=lights, ambient=ambient, edges=edges)
    # the actor's own texture is C_d (white unless the material gives a colour), not its colour
    names = taken_names(material, skip=frozenset({"color"}) if actor.GetTexture() is not None else frozenset())
    read = PropertyDefaults(actor, given, names)
    settings = read.settings()
    model = settings.material.model
    if actor.GetProperty().GetInterpolation() == VTK_PBR:
        raise argument_error("actor", "the actor is physically based (pbr=True), and no shadepipe model reads its metallic "
                             "and roughness: add it with pbr=False, or leave it to VTK")
    if not actor.GetProperty().GetLighting() and get_model(model).lights != "none":  # VTK passes it no normals
        raise argument_error("actor", f"the actor has lighting off (lighting=False) and {model} shades from lights: "
                             "add it with lighting=True, or use model: unlit")
    if isinstance(renderer, pv.Plotter):
        renderer = holder(renderer, actor)
    if renderer is None and any(light.frame == "world" for light in settings.lights or ()):
        raise argument_error("lights", "world-frame lights need renderer= (the plotter or vtkRenderer that shows the actor)")
    shading = ActorShading.of(actor, settings, interpolation, interpolation_space, own_lights=lights is None and renderer is not None,
                              impostor=impostor)
    shader = shading.compose(shading.lights(renderer))
    if shader.textures and renderer is None:
        raise argument_error("renderer", f"{settings.material.model} needs renderer= to upload its table")
    applied = AppliedMaterial.bind(shading, shader, renderer)
    if renderer is None:
        return applied.binding
    applied.added_lights += ensure_normals_passed(renderer)
    shadows = draws_shadows(renderer)
    if shadows:
        warn_shadows(actor, model)
    add_edge_lines(applied, settings, mesh_of(actor), renderer)
    applied.binding.attach(renderer, Follower(applied, shading, read, warned_shadows=shadows).on_render)
    window = renderer.GetRenderWindow()
    if renderer.HasViewProp(actor) and window is not None and (window.GetOffScreenRendering() or window.GetMapped()):
        try:
            with compile_errors_raised():
                window.Render()
        except ShaderCompileError:
            remove_material(actor)
            raise
    return applied.binding


def holder(plotter: pv.Plotter, actor: vtkActor) -> vtkRenderer:
    """The subplot of ``plotter`` that shows ``actor`` (the active one when none does yet)."""
    return next((r for r in plotter.renderers if r.HasViewProp(actor)), plotter.renderer)


def remove_material(actor: vtkActor) -> None:
    """Undo :func:`apply_material` on ``actor``: VTK's own lighting (and mapper) again. No-op otherwise."""
    applied = applied_to(actor)
    if applied is not None:
        applied.undo()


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
    two_sided: bool = True,
    edges: dict | None = None,
    interpolation_space: str = "perspective",
    **add_mesh_kwargs,
) -> pv.Actor:
    """``plotter.add_mesh`` with a shadepipe material; returns the actor as ``Plotter.add_mesh`` does.

    ``mesh`` is any PyVista or VTK dataset; a ``MultiBlock``'s blocks are combined, as a pipeline
    file's ``.vtm`` is. ``filters`` are a pipeline file's ``filters:`` steps (``[{"clean": {}}, {"normals":
    {"crease_angle": 30}}]``), run in order on a copy of ``mesh`` (grids: their outer surface).
    As in a pipeline file, a lit model gets ``normals`` with its defaults when the filters
    left none, and ``interpolation="flat"`` explodes the faces. ``edges`` is a pipeline file's
    ``edges:`` mapping (gooch and gooch_metal draw silhouettes and creases unless it says
    otherwise), drawn as separate line actors added to the plotter. ``material`` defaults to
    ``{"model": "blinn_phong"}``; the other keywords go to :func:`apply_material` (lit by
    the plotter's own lights unless ``lights`` is given), the rest to ``Plotter.add_mesh``:
    its ``color=``, ``specular=``, ``specular_power=``... are the material's defaults, and a
    field neither sets has a pipeline file's default ("The actor's property"). Points and lines
    with ``render_points_as_spheres=True`` or ``render_lines_as_tubes=True`` and no ``filters`` are
    added as they are, and shaded as spheres or tubes ("Points and lines").
    """
    material = {"model": "blinn_phong"} if material is None else material
    check_interpolation(interpolation, "add_mesh")
    given = {"material": material, "filters": filters or [], "color_space": color_space} | _given(edges=edges)
    settings = parse_settings("add_mesh", given)
    mesh = dataset(mesh)
    try:
        surface = mesh if not filters and asks_for_impostors(mesh, add_mesh_kwargs) else \
            shading_mesh(mesh, settings.filters, settings.material, interpolation)[0]
    except FilterError as exc:
        raise argument_error(f"filters[{exc.index}].{exc.name}", str(exc), "add_mesh") from None
    except SourceError as exc:
        raise argument_error("mesh", str(exc), "add_mesh") from None
    except MaterialInputError as exc:
        raise argument_error(f"material.{exc.field}", str(exc), "add_mesh") from None
    if mesh.active_scalars_name is None:  # arrays the filters added are not colours to map
        surface.point_data.active_scalars_name = None
        surface.cell_data.active_scalars_name = None
    lit = get_model(settings.material.model).lights != "none"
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
    add_edge_lines(applied_to(actor), settings, surface, plotter.renderer)  # from the filtered mesh, at its crease angle
    return actor


def dataset(mesh) -> pv.DataSet:
    """:func:`add_mesh`'s ``mesh`` as a PyVista dataset, a ``MultiBlock``'s blocks combined (as a
    pipeline file's ``.vtm``); anything else is a :class:`~pipeline.errors.PipelineError` naming ``mesh``."""
    if isinstance(mesh, vtkMultiBlockDataSet):
        mesh = pv.wrap(mesh).combine(merge_points=False)
    if not isinstance(mesh, vtkDataSet):
        what = "None" if mesh is None else f"a {type(mesh).__name__}"
        raise argument_error("mesh", f"expected a PyVista or VTK dataset (pyvista.PolyData, a grid, a MultiBlock), got {what}",
                             "add_mesh")
    return pv.wrap(mesh)


def _given(**arguments) -> dict:
    """The arguments given (not None), by name."""
    return {name: value for name, value in arguments.items() if value is not None}
