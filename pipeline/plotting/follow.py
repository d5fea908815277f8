"""Following an actor after its material is applied, at the start of every render: its
renderer's lights (new values, or a new shader when their layout changes), PyVista's
``show_edges`` switched later, and its removal from the renderer (which removes the material)."""
from __future__ import annotations

import warnings
from dataclasses import dataclass

from vtkmodules.vtkRenderingCore import vtkRenderer

from pipeline.errors import PipelineError
from pipeline.lighting import get_model
from pipeline.lights.vtk_lights import lights_layout
from pipeline.plotting.actor_property import PropertyDefaults
from pipeline.plotting.actors import draws_shadows, ensure_normals_passed, warn_shadows
from pipeline.plotting.bind import AppliedMaterial
from pipeline.plotting.impostors import still_drawn
from pipeline.plotting.shading import ActorShading
from pipeline.shaders.compose import handed_lights
from pipeline.shaders.composed import ComposedShader


@dataclass
class Follower:
    """The render observer of one applied material."""

    applied: AppliedMaterial
    shading: ActorShading
    defaults: PropertyDefaults  # the fields the actor's property gives, read again when it changes
    warned_shadows: bool = False  # said once while the renderer draws shadows
    light_problem: str = ""  # the renderer's lights' last problem, said once until it changes

    def on_render(self, renderer: vtkRenderer) -> None:
        """Before ``renderer`` draws: remove the material of an actor no longer in it (or whose
        lighting was switched off, or its spheres or tubes, with a warning), re-compose when ``show_edges`` switched,
        follow the renderer's lights."""
        actor, binding = self.shading.actor, self.applied.binding
        if not renderer.HasViewProp(actor):  # removed from the renderer (Plotter.remove_actor): so is the material
            if self.applied.shown:
                self.applied.undo()
            return
        self.applied.shown = True
        model = self.shading.material.model
        if not actor.GetProperty().GetLighting() and get_model(model).lights != "none":  # VTK passes no normals now
            self.applied.undo()
            warnings.warn(f"apply_material: the actor's lighting was switched off (lighting=False): its {model} material "
                          "is removed, and VTK draws it unlit", RuntimeWarning, stacklevel=1)
            return
        changed = still_drawn(actor, self.shading.impostor)
        if changed:  # spheres or tubes switched off (or on): VTK's program has another normal, or none
            self.applied.undo()
            warnings.warn(f"apply_material: {changed}; its {model} material is removed, and VTK draws it", RuntimeWarning,
                          stacklevel=1)
            return
        shadows = draws_shadows(renderer)
        if shadows and not self.warned_shadows:
            warn_shadows(actor, model)
        self.warned_shadows = shadows
        if self.defaults.names and self.defaults.changed():  # a.prop.color = "red": the material's default too
            self._follow_property(renderer)
        if binding.shader.edges != self.shading.shows_edges():  # show_edges switched: VTK's edge uniforms come or go
            binding.install(self._with_edges_now())
        if self.shading.own_lights:
            try:
                self._follow_lights(renderer)
                self.light_problem = ""
            except PipelineError as exc:  # a light set later that no light type reads: say so, keep the last shader
                if str(exc) != self.light_problem:
                    warnings.warn(f"{exc}; the last good lights are kept", RuntimeWarning, stacklevel=1)
                self.light_problem = str(exc)

    def _with_edges_now(self) -> ComposedShader:
        """The installed shader again, under its own lights (the renderer's are followed next),
        with VTK's edges as the property has them now: the last one no longer compiles."""
        lights = list(self.applied.binding.shader.lights)
        if not lights and get_model(self.shading.material.model).lights == "key":  # drawn dark
            return self.shading.dark()
        return self.shading.compose(lights)

    def _follow_property(self, renderer: vtkRenderer) -> None:
        """Re-read the fields the property gives; a value the model cannot take is a warning
        naming it, and the last good shader stays."""
        s = self.shading
        try:
            settings = self.defaults.settings()
            self.shading = ActorShading.of(s.actor, settings, s.interpolation, s.interpolation_space, s.own_lights, s.impostor)
            self.applied.binding.install(self.shading.compose(self.shading.lights(renderer)))
        except PipelineError as exc:
            warnings.warn(f"apply_material: {exc}; the last good material is kept", RuntimeWarning, stacklevel=1)

    def _follow_lights(self, renderer: vtkRenderer) -> None:
        binding, model = self.applied.binding, get_model(self.shading.material.model)
        key = model.lights == "key"
        self.applied.added_lights += ensure_normals_passed(renderer)
        now = self.shading.lights(renderer)
        handed = handed_lights(model, now) if now or not key else ()
        if lights_layout(handed) == lights_layout(binding.shader.lights):
            binding.set_lights(handed, self.shading.settings.color_space)
        elif handed or not key:  # another number or kind of light: a new shader
            binding.install(self.shading.compose(now))
        else:  # a key-light model, every light switched off: dark, as VTK draws a scene without lights
            binding.install(self.shading.dark())
            warnings.warn(f"apply_material: {self.shading.material.model} shades from a key light, and the renderer has no "
                          "light on: the actor is drawn black until one is", RuntimeWarning, stacklevel=1)
