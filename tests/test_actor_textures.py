"""apply_material keeps a PyVista actor's own texture (``add_mesh(texture=...)``) as C_d (docs/README.md#textures)."""
from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv

import pipeline

TEXELS = np.random.default_rng(0).integers(0, 256, (8, 16, 3)).astype(np.uint8)


def render(material=None, color_space="display", texture=True) -> np.ndarray:
    pl = pv.Plotter(off_screen=True, window_size=(80, 80))
    pl.ren_win.SetMultiSamples(0)
    mesh = pv.Sphere(theta_resolution=48, phi_resolution=48).texture_map_to_sphere()
    actor = pl.add_mesh(mesh, texture=pv.Texture(TEXELS) if texture else None, ambient=0.0, diffuse=1.0, specular=0.0)
    pl.camera_position = "xy"
    if material is not None:
        pipeline.apply_material(actor, material, renderer=pl, color_space=color_space)
    pl.render()
    image = pl.screenshot(return_img=True)
    if material is not None:
        pipeline.remove_material(actor)
        assert "UV" not in actor.GetMapper().GetInput().point_data  # what apply_material added is gone
    pl.close()
    return image


def test_lambert_on_a_textured_actor_matches_vtks_own_textured_lighting():
    own = render()
    ours = render({"model": "lambert", "ambient": 0.0})
    # measured: 0 levels on every pixel (display mode: VTK multiplies the encoded texel into the
    # encoded diffuse colour, as C_d = texel × color does there). Deliberate mistake: VTK's own
    # multiply left in as well (the texel twice) is 57 levels off
    assert np.abs(own.astype(int) - ours.astype(int)).max() <= 1


@pytest.mark.parametrize("model", ["phong", "gooch"])
def test_every_model_that_reads_cd_takes_the_actors_texture(model):
    textured = render({"model": model}, color_space="linear")
    plain = render({"model": model}, color_space="linear", texture=False)
    # the texels (random colours) show: measured mean differences 24 (phong), 15 (gooch) levels
    assert np.abs(textured.astype(int) - plain.astype(int)).mean() > 7
