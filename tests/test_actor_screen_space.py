"""apply_material's ``interpolation_space`` (docs/README.md#textures): ``screen`` interpolates an actor's mapped
data colours and its own texture's coordinates without the perspective division, as a pipeline
file does; ``perspective`` stays perspective-correct. The plane of tests/test_textures.py,
coloured by elevation along y (and textured), against the pipeline file that says the same."""
from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv

import pipeline
from tests.test_textures import CAMERA, H, W, checker_scene

MATERIAL = {"model": "lambert", "ambient": 0.0}


def elevation_scene(space: str) -> pipeline.Scene:
    cfg = checker_scene(space=space)
    cfg["objects"][0]["filters"] = [{"elevation": {"low": [0, -1, 0], "high": [0, 1, 0]}}]
    cfg["objects"][0]["material"] = MATERIAL | {"color": {"array": "elevation", "cmap": "gray"}}
    return pipeline.load(cfg)


def user_render(mesh: pv.PolyData, space: str, **add_mesh_kwargs) -> np.ndarray:
    pl = pv.Plotter(off_screen=True, window_size=(W, H), lighting=None)
    pl.ren_win.SetMultiSamples(0)
    pl.set_background("black")
    actor = pl.add_mesh(mesh, **add_mesh_kwargs)
    pipeline.apply_material(actor, MATERIAL, lights=[{"type": "directional", "direction": [0, 0, -1]}], renderer=pl,
                            interpolation_space=space)
    pl.camera_position = [CAMERA["position"], CAMERA["focal_point"], CAMERA["view_up"]]
    pl.camera.view_angle = CAMERA["view_angle"]
    pl.reset_camera_clipping_range()
    pl.ren_win.Render()
    image = pl.screenshot(return_img=True)[..., :3].astype(int)
    pl.close()
    return image


def test_screen_space_reaches_an_actors_mapped_colours():
    images = {}
    for space in ("perspective", "screen"):
        scene = elevation_scene(space)
        mesh = scene.objects[0].mesh.copy()
        got = user_render(mesh, space, scalars="elevation", cmap="gray", show_scalar_bar=False)
        expected = scene.render().astype(int)
        # measured: 0 levels against the pipeline file in both spaces. Deliberate mistake: the
        # colour texture's coordinates left perspective-correct (point_colors=False) is 66 off
        assert np.abs(got - expected).max() <= 1, space
        images[space] = got
    assert np.abs(images["screen"] - images["perspective"]).max() > 30  # the two differ visibly (measured: 66)


def test_screen_space_reaches_an_actors_own_texture():
    checker = np.kron((np.indices((4, 8)).sum(axis=0) % 2), np.ones((8, 8))).astype(np.uint8) * 200 + 30
    texture = pv.Texture(np.repeat(checker[..., None], 3, axis=2))
    mesh = pv.Plane(i_size=2, j_size=2, i_resolution=1, j_resolution=1)  # two triangles: screen space bends
    perspective, screen = (user_render(mesh, space, texture=texture) for space in ("perspective", "screen"))
    differs = np.abs(screen - perspective).max(axis=-1) > 100
    # measured: 21 % of the image's pixels (of 51 % on the plane) swap squares. Deliberate mistake: interpolation_space not
    # handed to compose gives 0 %
    assert differs.mean() > 0.05


def test_a_bad_interpolation_space_is_a_located_error():
    pl = pv.Plotter(off_screen=True, window_size=(20, 20))
    actor = pl.add_mesh(pv.Plane())
    with pytest.raises(pipeline.PipelineError, match=r"apply_material.*interpolation_space.*'perspective' or 'screen'.*'warp'"):
        pipeline.apply_material(actor, MATERIAL, renderer=pl, interpolation_space="warp")
    assert not hasattr(actor, "_shadepipe")
    pl.close()
