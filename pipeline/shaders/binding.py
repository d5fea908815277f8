"""Install a composed shader on a VTK actor and keep its view-space uniforms current."""
from __future__ import annotations

from contextlib import contextmanager
from typing import Iterator

import numpy as np
import pyvista as pv
from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer
from vtkmodules.vtkRenderingOpenGL2 import vtkShader

from pipeline.errors import ShaderCompileError
from pipeline.shaders.compose import ComposedShader
from pipeline.vtk_messages import captured_vtk_messages, message_text


def set_uniforms(uniforms, values: dict) -> None:
    """Set ``sp_*`` values on a ``vtkUniforms``: floats, ints and 3-vectors."""
    for name, value in values.items():
        if isinstance(value, tuple):
            uniforms.SetUniform3f(name, value)
        elif isinstance(value, int) and not isinstance(value, bool):
            uniforms.SetUniformi(name, value)
        else:
            uniforms.SetUniformf(name, float(value))


class ShaderBinding:
    """A composed shader on one actor; :meth:`update_view` moves lights into view space."""

    def __init__(self, actor: vtkActor, shader: ComposedShader):
        self.actor = actor
        self.shader = shader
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

    def update_view(self, renderer: vtkRenderer) -> None:
        camera = renderer.GetActiveCamera()
        view = pv.array_from_vtkmatrix(camera.GetViewTransformMatrix())
        set_uniforms(self.uniforms, self.shader.view_uniforms(view, bool(camera.GetParallelProjection())))

    def attach(self, renderer: vtkRenderer) -> int:
        """Update the view uniforms at the start of every render of ``renderer``; returns the observer id."""
        return renderer.AddObserver("StartEvent", lambda *_: self.update_view(renderer))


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
