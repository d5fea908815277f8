"""A filter added from outside the package with one line: a pipeline file names it, it renders,
its errors are located, and its ``changes_shape`` flag decides how the reference shades it."""
from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv
from pydantic import Field

import pipeline
from pipeline import PipelineError
from pipeline.config.filter_steps import FILTERS, FilterKind, register_filter, rebuild_filter_steps
from pipeline.config.schema import json_schema
from pipeline.reference import render_reference
from pipeline.reference.raycast import has_exact
from pipeline.values.fields import StrictModel

RADIUS, SCALE, WIDTH, HALF_VIEW = 0.5, 0.5, 200, 1.0


class ScaleParams(StrictModel):
    factor: float = Field(gt=0, description="points are multiplied by it")


def scale(mesh: pv.PolyData, factor: float) -> pv.PolyData:
    """Every point multiplied by ``factor`` (about the origin)."""
    out = mesh.copy()
    out.points = np.asarray(mesh.points) * factor
    return out


@pytest.fixture(params=[True, False], ids=["changes_shape", "keeps_shape"])
def toy(request):
    """The toy filter ``scale`` registered for one test, flagged ``changes_shape`` or not."""
    before = json_schema()
    register_filter("scale", FilterKind(ScaleParams, scale, changes_shape=request.param))
    yield request.param
    del FILTERS["scale"]
    rebuild_filter_steps()
    assert json_schema() == before


def scene_file(tmp_path, factor=SCALE):
    path = tmp_path / "scaled.yaml"
    path.write_text(f"""\
render: {{size: [{WIDTH}, {WIDTH}], background: black}}
camera: {{position: [0, 0, 5], focal_point: [0, 0, 0], projection: parallel, parallel_scale: {HALF_VIEW}}}
objects:
  - source: {{primitive: sphere, radius: {RADIUS}, resolution: 90}}
    filters: [{{scale: {{factor: {factor}}}}}, normals]
""")
    return path


def test_a_registered_filter_runs_from_a_pipeline_file(tmp_path, toy):
    scene = pipeline.load(scene_file(tmp_path))
    radii = np.linalg.norm(scene.objects[0].mesh.points, axis=1)
    np.testing.assert_allclose(radii, RADIUS * SCALE, rtol=1e-6)
    image = scene.render()
    lit = np.any(image[..., :3] > 0, axis=2).mean()
    disk = np.pi * (RADIUS * SCALE) ** 2 / (2 * HALF_VIEW) ** 2  # the scaled sphere's share of the view
    assert lit == pytest.approx(disk, rel=0.04)


def test_the_schema_and_errors_know_a_registered_filter(tmp_path, toy):
    schema = json_schema()
    assert schema["$defs"]["FilterStep"]["properties"]["scale"]["anyOf"][0] == {"$ref": "#/$defs/ScaleParams"}
    with pytest.raises(PipelineError) as info:
        pipeline.load(scene_file(tmp_path, factor=0))
    assert [str(p) for p in info.value.problems] == [
        f"{tmp_path / 'scaled.yaml'}:5 objects[0].filters[0].scale.factor: must be > 0.0, got 0"]
    with pytest.raises(PipelineError, match="unknown filter 'twist'; choose from clean, .*, feature_edges, scale$"):
        pipeline.load({"objects": [{"source": {"primitive": "sphere"}, "filters": ["twist"]}]})
    with pytest.raises(ValueError, match="already registered"):
        register_filter("scale", FilterKind(ScaleParams, scale))


def test_changes_shape_decides_whether_the_reference_ray_casts_the_primitive(tmp_path, toy):
    scene = pipeline.load(scene_file(tmp_path))
    (obj,) = scene.objects
    assert has_exact(obj) is not toy
    ref = render_reference(scene)
    radii = np.linalg.norm(ref.points[ref.object_index == 0], axis=1)
    if toy:  # the mesh the filter made, shaded from its G-buffers: within the facets' sag of the scaled sphere
        assert ref.methods == ["gbuffer"]
        assert np.all(np.abs(radii - RADIUS * SCALE) < RADIUS * SCALE * (1 - np.cos(np.pi / 90)) * 2)
    else:  # the exact primitive, which a filter that keeps the shape leaves as it was
        assert ref.methods == ["exact"]
        np.testing.assert_allclose(radii, RADIUS, rtol=1e-9)
