"""What an actor's shader is composed from: the validated material and settings, and what the
actor itself shows (mapped scalars, its own texture, PyVista's ``show_edges``), read once when
the material is applied. :meth:`ActorShading.compose` makes the shader for the lights of the
moment (:meth:`ActorShading.lights`)."""
from __future__ import annotations

from dataclasses import dataclass

from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer

from pipeline.config.material import MaterialSettings
from pipeline.config.schema import Material
from pipeline.detail.kind import SurfaceInputError
from pipeline.detail.texture import TextureInput
from pipeline.lighting import get_model
from pipeline.lights import Light
from pipeline.lights.vtk_lights import brightest_first, renderer_lights
from pipeline.plotting.actor_texture import actor_texture
from pipeline.plotting.actors import cell_scalars, has_scalars
from pipeline.plotting.arguments import argument_error
from pipeline.shaders.compose import compose
from pipeline.shaders.composed import ComposedShader
from pipeline.values.colors import BLACK, WHITE

#: What a key-light model's actor is drawn with while the renderer has no light on.
DARK = get_model("unlit").Params(model="unlit", color=BLACK)


@dataclass(frozen=True)
class ActorShading:
    """The inputs of an actor's shader apart from its lights."""

    actor: vtkActor
    material: Material  # with C_d white under the actor's own texture, unless the material gives one
    settings: MaterialSettings
    interpolation: str
    interpolation_space: str
    shows_scalars: bool  # the mapper colours by an array (add_mesh(scalars=...)): those colours are C_d
    cell_array: str | None  # the cell array it colours by, None for point scalars or none
    point_colors: bool  # point scalars VTK looks up at interpolated coordinates (interpolate_before_map)
    texture: TextureInput | None  # the actor's own texture (add_mesh(texture=...)), C_d
    own_lights: bool  # lit by the renderer's lights, not by lights given
    given_lights: list[Light]  # the lights= given, or a pipeline file's default (the paper's key light for gooch)
    impostor: str | None = None  # VTK draws the actor as spheres or tubes (pipeline.plotting.impostors)

    @classmethod
    def of(cls, actor: vtkActor, settings: MaterialSettings, interpolation: str, interpolation_space: str,
           own_lights: bool, impostor: str | None = None) -> ActorShading:
        """Read what ``actor`` shows; :class:`~pipeline.errors.PipelineError` for Gouraud over
        cell scalars (no colour per vertex) and for a texture shadepipe cannot read."""
        mapper = actor.GetMapper()
        shows_scalars = bool(mapper.GetScalarVisibility()) and has_scalars(mapper)
        cell_array = cell_scalars(mapper) if shows_scalars else None
        if cell_array is not None and interpolation == "gouraud":
            message = (f"gouraud colours and lights at the vertices, and the actor's scalars {cell_array!r} are a cell array "
                       "(one colour per face): use interpolation 'phong' or 'flat', or point scalars")
            raise argument_error("interpolation", message)
        try:
            texture = actor_texture(actor)
        except ValueError as exc:
            raise argument_error("actor", str(exc)) from None
        material = settings.material
        if texture is not None and "color" in type(material).model_fields and "color" not in material.model_fields_set:
            material = material.model_copy(update={"color": WHITE})  # the texture as it is, as under a material's texture:
        # VTK looks point scalars up in its colour texture at interpolated coordinates (PyVista's
        # interpolate_before_map): screen space must interpolate those too
        point_colors = shows_scalars and cell_array is None and bool(mapper.GetInterpolateScalarsBeforeMapping())
        return cls(actor, material, settings, interpolation, interpolation_space, shows_scalars, cell_array, point_colors,
                   texture, own_lights, settings.object_lights(), impostor)

    def lights(self, renderer: vtkRenderer | None) -> list[Light]:
        """The lights the actor is shaded by now: the renderer's own (the brightest first for a
        key-light model) when no lights were given, else the given ones."""
        if not self.own_lights:
            return self.given_lights
        own = renderer_lights(renderer)
        return brightest_first(own) if get_model(self.material.model).lights == "key" else own

    def shows_edges(self) -> bool:
        """PyVista's ``show_edges`` as the property has it now."""
        return bool(self.actor.GetProperty().GetEdgeVisibility())

    def compose(self, lights: list[Light]) -> ComposedShader:
        """The shader under ``lights``; :class:`~pipeline.errors.PipelineError` naming the
        material's input or the lights (a key-light model and no light) otherwise."""
        s = self.settings
        try:
            return compose(self.material, lights, s.ambient, s.two_sided, s.color_space, self.interpolation,
                           self.interpolation_space, mapped_colors=self.shows_scalars, edges=self.shows_edges(),
                           point_colors=self.point_colors, texture=self.texture, impostor=self.impostor)
        except SurfaceInputError as exc:
            raise argument_error(f"material.{exc.field}" if self.texture is None else "actor", str(exc)) from None
        except ValueError as exc:  # e.g. a key-light model and no light
            raise argument_error("lights", str(exc) + (" (the renderer has no light on)" if self.own_lights else "")) from None

    def dark(self) -> ComposedShader:
        """The shader of a key-light model while no light is on: black, as VTK draws a scene without lights."""
        s = self.settings
        return compose(DARK, [], s.ambient, s.two_sided, s.color_space, self.interpolation, self.interpolation_space,
                       edges=self.shows_edges(), impostor=self.impostor)
