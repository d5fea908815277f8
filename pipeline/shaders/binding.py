"""Install a composed shader on a VTK actor: replacements, uniforms, vertex attributes, float tables."""
from __future__ import annotations

import warnings
from contextlib import contextmanager
from dataclasses import replace
from typing import Iterator

import numpy as np
import pyvista as pv
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_OBJECT
from vtkmodules.vtkCommonCore import VTK_FLOAT, vtkCommand
from vtkmodules.vtkCommonDataModel import vtkDataObject
from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer
from vtkmodules.vtkRenderingOpenGL2 import vtkShader, vtkTextureObject

from pipeline.errors import ShaderCompileError, short
from pipeline.vtk_side.vtk_messages import captured_vtk_messages, message_text
from pipeline.shaders.composed import ComposedShader


#: The largest float32: a uniform beyond it would be infinite in the shader.
FLOAT32_MAX = float(np.finfo(np.float32).max)


def set_uniforms(uniforms, values: dict) -> None:
    """Set ``sp_*`` values on a ``vtkUniforms``: floats, ints, 3-vectors (tuples) and float arrays
    (lists). A value that is not finite in float32 is a ``ValueError``, and then none is set."""
    for name, value in values.items():
        if not np.all(np.abs(np.asarray(value, dtype=np.float64)) <= FLOAT32_MAX):
            raise ValueError(f"the shader value {name} would be {short(value)}, not a finite float32")
    for name, value in values.items():
        if isinstance(value, tuple):
            uniforms.SetUniform3f(name, value)
        elif isinstance(value, list):
            uniforms.SetUniform1fv(name, len(value), [float(c) for c in value])
        elif isinstance(value, int) and not isinstance(value, bool):
            uniforms.SetUniformi(name, value)
        else:
            uniforms.SetUniformf(name, float(value))


#: The key under which PyVista (0.48+) tracks shadepipe's replacements, so that PyVista's own
#: shader features (camera distortion, point sprites, MIP) keep theirs.
FEATURE = "shadepipe"
_STAGES = {vtkShader.Vertex: "vertex", vtkShader.Fragment: "fragment", vtkShader.Geometry: "geometry"}
#: Where the parts of a ComposedShader go (stage, tag, whether the tag is kept), in the order
#: vertex_dec, vertex_impl, geometry_dec, geometry_impl, fragment_dec, fragment_impl.
_PLACES = (
    (vtkShader.Vertex, "//VTK::Light::Dec", True),
    (vtkShader.Vertex, "//VTK::CustomEnd::Impl", True),
    (vtkShader.Geometry, "//VTK::Light::Dec", True),
    (vtkShader.Geometry, "//VTK::Light::Impl", True),
    (vtkShader.Fragment, "//VTK::Light::Dec", True),
    (vtkShader.Fragment, "//VTK::Light::Impl", False),
)
#: Where the fragment shader's #extension lines go: after VTK's #version line, which replaces
#: this tag after ours has run (an extension line must come before any code).
_EXTENSIONS = (vtkShader.Fragment, "//VTK::System::Dec", True)
#: Where VTK applies an actor's own texture (dropped when the surface stage reads it instead).
_VTK_TEXTURE = (vtkShader.Fragment, "//VTK::TCoord::Impl")


class ShaderBinding:
    """A composed shader on one actor; :meth:`update_view` moves lights (and a constant
    direction field) into view space."""

    def __init__(self, actor: vtkActor, shader: ComposedShader):
        self.actor = actor
        self.shader = shader
        self._tables: list[vtkTextureObject] = []
        self._observers: list[tuple[object, int]] = []
        self.install(shader)
        mapper = actor.GetMapper()
        for attribute in shader.attributes:
            mapper.MapDataArrayToVertexAttribute(
                attribute.glsl_name, attribute.array, vtkDataObject.FIELD_ASSOCIATION_POINTS, -1
            )

    def install(self, shader: ComposedShader) -> None:
        """Put ``shader``'s replacements and uniforms on the actor in place of this binding's
        previous ones; other replacements and uniforms on the actor are left alone."""
        self.remove_replacements()
        self.shader = shader
        # replace-first: ours runs before VTK's own substitutions. Dec tags and CustomEnd keep
        # their tag (VTK's text then lands in front of ours); Light::Impl loses it, so VTK's
        # lighting code is never inserted.
        texts = (shader.vertex_dec, shader.vertex_impl, shader.geometry_dec, shader.geometry_impl, shader.fragment_dec,
                 shader.fragment_impl)
        for (stage, tag, keep), text in zip((_EXTENSIONS,) + _PLACES, (shader.fragment_system_dec,) + texts):
            if text or not keep:
                self._add_replacement(stage, tag, (tag + "\n" if keep else "") + text)
        if shader.vtk_texture_off:  # VTK would multiply the actor's texture into the colour once more
            self._add_replacement(*_VTK_TEXTURE, "")
        self.uniforms = self._custom_uniforms()[0 if shader.shading_stage == "vertex" else 1]
        set_uniforms(self.uniforms, shader.uniforms)
        # Declare the view-space uniforms now, so later updates change values, never the list.
        set_uniforms(self.uniforms, shader.view_uniforms(np.eye(4), parallel=False))

    def _custom_uniforms(self):
        prop = self.actor.GetShaderProperty()
        return prop.GetVertexCustomUniforms(), prop.GetFragmentCustomUniforms()

    def _add_replacement(self, stage: int, tag: str, text: str) -> None:
        if hasattr(self.actor, "add_shader_replacement"):  # PyVista >= 0.48: tracked by feature
            self.actor.add_shader_replacement(_STAGES[stage], tag, text, replace_first=True, _feature_name=FEATURE)
        else:
            self.actor.GetShaderProperty().AddShaderReplacement(stage, tag, True, text, False)

    def remove_replacements(self) -> None:
        """Take this binding's replacements and ``sp_*`` uniforms off the actor."""
        if hasattr(self.actor, "clear_shader_replacements"):
            self.actor.clear_shader_replacements(_feature_name=FEATURE)
        else:
            prop = self.actor.GetShaderProperty()
            for stage, tag, _keep in (_EXTENSIONS,) + _PLACES + (_VTK_TEXTURE + (False,),):
                prop.ClearShaderReplacement(stage, tag, True)
        for uniforms in self._custom_uniforms():
            names = [uniforms.GetNthUniformName(i) for i in range(uniforms.GetNumberOfUniforms())]
            for name in names:
                if name.startswith("sp_"):
                    uniforms.RemoveUniform(name)

    def set_lights(self, lights: tuple, color_space: str) -> None:
        """New values for lights of the same layout (kinds, falloffs) as the installed ones."""
        self.shader = replace(self.shader, lights=tuple(lights))
        values: dict = {}
        for i, light in enumerate(lights):
            values |= light.static_uniforms(i, color_space)
        set_uniforms(self.uniforms, values)

    def update_view(self, renderer: vtkRenderer) -> None:
        camera = renderer.GetActiveCamera()
        view = pv.array_from_vtkmatrix(camera.GetViewTransformMatrix())
        model = pv.array_from_vtkmatrix(self.actor.GetMatrix())
        set_uniforms(self.uniforms, self.shader.view_uniforms(view, bool(camera.GetParallelProjection()), model))

    def attach(self, renderer: vtkRenderer, on_render=None) -> int:
        """Update the view uniforms at the start of every render of ``renderer`` (after
        ``on_render(renderer)``, if given) and bind the shader's tables whenever its program is
        used; returns the render observer's id. :meth:`detach` removes both observers."""
        if self.shader.textures:
            mapper = self.actor.GetMapper()
            self._observers.append((mapper, mapper.AddObserver(vtkCommand.UpdateShaderEvent, self._table_binder(renderer))))

        def start(*_):
            try:
                if on_render is not None:
                    on_render(renderer)
                self.update_view(renderer)
            except Exception as exc:  # VTK would print a traceback and render on: say it in one line
                message = "; ".join(line for line in str(exc).splitlines() if line.strip())
                warnings.warn(f"apply_material: actor {actor_label(self.actor)}: {message}; the last good shader is kept",
                              RuntimeWarning, stacklevel=1)

        tag = renderer.AddObserver("StartEvent", start)
        self._observers.append((renderer, tag))
        return tag

    def detach(self) -> None:
        """Remove the observers :meth:`attach` added and free the tables."""
        for subject, tag in self._observers:
            subject.RemoveObserver(tag)
        self._observers.clear()
        self.release()

    def _table_binder(self, renderer: vtkRenderer):
        """An UpdateShaderEvent callback that uploads the float tables once (GL_RGB32F, nearest:
        read back bit-exact) and binds them to their samplers."""
        textures = self.shader.textures

        @calldata_type(VTK_OBJECT)
        def bind(_mapper, _event, program):
            if program is None:
                return
            if not self._tables:
                for texture in textures:
                    table = vtkTextureObject()
                    table.SetContext(renderer.GetRenderWindow())
                    rows, columns, _ = texture.data.shape
                    table.Create2DFromRaw(columns, rows, 3, VTK_FLOAT, np.ascontiguousarray(texture.data, dtype=np.float32))
                    table.SetMinificationFilter(vtkTextureObject.Nearest)
                    table.SetMagnificationFilter(vtkTextureObject.Nearest)
                    self._tables.append(table)
            for texture, table in zip(textures, self._tables):
                table.Activate()
                program.SetUniformi(texture.name, table.GetTextureUnit())

        return bind

    def release(self) -> None:
        """Free the GL tables (call while the window still exists)."""
        for table in self._tables:
            table.ReleaseGraphicsResources(table.GetContext())
        self._tables.clear()


def actor_label(actor: vtkActor) -> str:
    """An actor as messages name it: its PyVista name (``add_mesh(name=...)``), else its class."""
    return repr(getattr(actor, "name", None) or type(actor).__name__)


@contextmanager
def compile_errors_raised() -> Iterator[None]:
    """Raise :class:`ShaderCompileError` with VTK's log if a shader fails during the block.

    VTK logs a failed compile and still renders an image from the broken program (VTK 9.7).
    """
    with captured_vtk_messages() as messages:
        yield
    failures = [message_text(m) for m in messages if "shader" in m.lower()]
    if failures:
        raise ShaderCompileError("\n".join(failures))
