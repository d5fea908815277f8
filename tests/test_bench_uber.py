"""The uber-shader benchmark races fairly: its general shader draws the composed shader's pixels."""
import importlib.util

import numpy as np
import pytest

from pipeline.vtk_side.pixels import window_pixels
from tests.conftest import ROOT

_spec = importlib.util.spec_from_file_location("bench_uber", ROOT / "benchmarks" / "bench_uber.py")
bench_uber = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(bench_uber)


@pytest.mark.parametrize("name", list(bench_uber.SCENES))
def test_uber_shader_draws_the_composed_pixels(name):
    material, lights = bench_uber.SCENES[name]
    spec = bench_uber.scene_dict(material, lights, (96, 72))
    composed, _ = bench_uber.build(spec, uber=False)
    uber, _ = bench_uber.build(spec, uber=True)
    try:
        a, b = window_pixels(composed.ren_win).astype(int), window_pixels(uber.ren_win).astype(int)
        assert (a.max(axis=2) > 0).sum() > 1000 and np.abs(a - b).max() <= 1
        # and it is the uber program that drew them: with no lights counted only the ambient is left
        uber.renderer.GetActors().GetItemAsObject(0).GetShaderProperty().GetFragmentCustomUniforms().SetUniformi("sp_u_count", 0)
        uber.ren_win.Render()
        assert window_pixels(uber.ren_win).max() < a.max() // 4
    finally:
        composed.close()
        uber.close()
