"""Install a composed shader on a VTK actor: replacements, uniforms, vertex attributes, float tables."""
from __future__ import annotations

from contextlib import contextmanager
from typing import Iterator

import numpy as np
import pyvista as pv
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_OBJECT
from vtkmodules.vtkCommonCore import VTK_FLOAT, vtkCommand
from vtkmodules.vtkCommonDataModel import vtkDataObject
from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer
from vtkmodules.vtkRenderingOpenGL2 import vtkShader, vtkTextureObject

from pipeline.errors import ShaderCompileError
from pipeline.shaders.compose import ComposedShader
from pipeline.vtk_messages import captured_vtk_messages, message_text


def set_uniforms(uniforms, values: dict) -> None:
    """Set ``sp_*`` values on a ``vtkUniforms``: floats, ints, 3-vectors (tuples) and float arrays (lists)."""
    for name, value in values.items():
        if isinstance(value, tuple):
            uniforms.SetUniform3f(name, value)
        elif isinstance(value, list):
            uniforms.SetUniform1fv(name, len(value), [float(c) for c in value])
        elif isinstance(value, int) and not isinstance(value, bool):
            uniforms.SetUniformi(name, value)
        else:
            uniforms.SetUniformf(name, float(value))


class ShaderBinding:
    """A composed shader on one actor; :meth:`update_view` moves lights (and a constant
    direction field) into view space."""

    def __init__(self, actor: vtkActor, shader: ComposedShader):
        self.actor = actor
        self.shader = shader
        self._tables: list[vtkTextureObject] = []
        prop = actor.GetShaderProperty()
        prop.ClearAllShaderReplacements()
        # replace-first: ours runs before VTK's own substitutions. Dec tags and CustomEnd keep
        # their tag (VTK's text then lands in front of ours); Light::Impl loses it, so VTK's
        # lighting code is never inserted.
        Vertex, Fragment = vtkShader.Vertex, vtkShader.Fragment
        for stage, tag, text, keep in (
            (Vertex, "//VTK::Light::Dec", shader.vertex_dec, True),
            (Vertex, "//VTK::CustomEnd::Impl", shader.vertex_impl, True),
            (Fragment, "//VTK::Light::Dec", shader.fragment_dec, True),
            (Fragment, "//VTK::Light::Impl", shader.fragment_impl, False),
        ):
            if text or not keep:
                prop.AddShaderReplacement(stage, tag, True, (tag + "\n" if keep else "") + text, False)
        for uniforms in (prop.GetVertexCustomUniforms(), prop.GetFragmentCustomUniforms()):
            uniforms.RemoveAllUniforms()
        self.uniforms = prop.GetVertexCustomUniforms() if shader.shading_stage == "vertex" else prop.GetFragmentCustomUniforms()
        set_uniforms(self.uniforms, shader.uniforms)
        # Declare the view-space uniforms now, so later updates change values, never the list.
        set_uniforms(self.uniforms, shader.view_uniforms(np.eye(4), parallel=False))
        mapper = actor.GetMapper()
        for attribute in shader.attributes:
            mapper.MapDataArrayToVertexAttribute(
                attribute.glsl_name, attribute.array, vtkDataObject.FIELD_ASSOCIATION_POINTS, -1
            )

    def update_view(self, renderer: vtkRenderer) -> None:
        camera = renderer.GetActiveCamera()
        view = pv.array_from_vtkmatrix(camera.GetViewTransformMatrix())
        model = pv.array_from_vtkmatrix(self.actor.GetMatrix())
        set_uniforms(self.uniforms, self.shader.view_uniforms(view, bool(camera.GetParallelProjection()), model))

    def attach(self, renderer: vtkRenderer) -> int:
        """Update the view uniforms at the start of every render of ``renderer`` and bind the
        shader's tables whenever its program is used; returns the render observer's id."""
        if self.shader.textures:
            self.actor.GetMapper().AddObserver(vtkCommand.UpdateShaderEvent, self._table_binder(renderer))
        return renderer.AddObserver("StartEvent", lambda *_: self.update_view(renderer))

    def _table_binder(self, renderer: vtkRenderer):
        """An UpdateShaderEvent callback that uploads the float tables once (GL_RGB32F, nearest:
        read back bit-exact, FACTS.md) and binds them to their samplers."""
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


@contextmanager
def compile_errors_raised() -> Iterator[None]:
    """Raise :class:`ShaderCompileError` with VTK's log if a shader fails during the block.

    VTK logs a failed compile and still renders an image from the broken program (FACTS.md).
    """
    with captured_vtk_messages() as messages:
        yield
    failures = [message_text(m) for m in messages if "shader" in m.lower()]
    if failures:
        raise ShaderCompileError("\n".join(failures))
