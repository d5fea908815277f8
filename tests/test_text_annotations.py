"""Text in pictures: ``annotations`` at PyVista's position names or pixels, object labels, and the
ambient trap's warning (docs/pipeline-file.md#textannotation)."""
import warnings

import numpy as np
import pytest

import pipeline
from pipeline import PipelineError
from pipeline.errors import FileWarning
from tests.conftest import run_cli

W, H = 240, 160


def red_pixels(annotations, objects=None) -> np.ndarray:
    spec = {"render": {"size": [W, H], "background": "black"}, "annotations": annotations,
            "camera": {"position": [0, 0, 12], "focal_point": [0, 0, 0]},
            "objects": objects or [{"source": {"primitive": "sphere", "radius": 1}, "material": {"model": "unlit", "color": "gray"}}]}
    image = pipeline.load(spec).render().astype(int)
    return (image[..., 0] > 120) & (image[..., 1] < 60) & (image[..., 2] < 60)


@pytest.mark.parametrize("position, rows, cols", [
    ("upper_left", slice(0, H // 3), slice(0, W // 2)),
    ("upper_right", slice(0, H // 3), slice(W // 2, W)),
    ("lower_left", slice(2 * H // 3, H), slice(0, W // 2)),
    ("lower_right", slice(2 * H // 3, H), slice(W // 2, W)),
    ("upper_edge", slice(0, H // 3), slice(W // 4, 3 * W // 4)),
    ("lower_edge", slice(2 * H // 3, H), slice(W // 4, 3 * W // 4)),
    ([20, 100], slice(H - 100 - 20, H - 100 + 1), slice(20, 80)),
])
def test_text_is_drawn_where_it_is_placed_and_nowhere_else(position, rows, cols):
    red = red_pixels([{"text": "Hi", "position": position, "color": "red", "size": 16}])
    inside = np.zeros_like(red)
    inside[rows, cols] = True
    assert red[inside].sum() > 20 and not red[~inside].any()


def test_an_objects_label_is_drawn_beside_it():
    red = red_pixels([], [{"source": {"primitive": "sphere", "radius": 1}, "label": "ball",
                           "material": {"model": "unlit", "color": "gray"}}])
    assert not red.any()  # labels take the default ink: white on black
    spec = {"render": {"size": [W, H], "background": "black"}, "camera": {"position": [0, 0, 12], "focal_point": [0, 0, 0]},
            "objects": [{"source": {"primitive": "sphere", "radius": 1}, "label": "ball", "material": {"model": "unlit", "color": "red"}}]}
    image = pipeline.load(spec).render().astype(int)
    white = (image > 200).all(axis=2)
    sphere = (image[..., 0] > 120) & (image[..., 1] < 60)
    ys, xs = np.nonzero(sphere)
    wy, wx = np.nonzero(white)
    assert white.sum() > 20 and wx.min() > xs.max() and wy.max() <= ys.min() + 20  # right of it, at its top


def test_position_errors_are_located():
    with pytest.raises(PipelineError) as info:
        pipeline.load({"annotations": [{"text": "a", "position": "top"}, {"text": "b", "position": [1.5, 2]}],
                       "objects": [{"source": {"primitive": "sphere"}}]})
    found = [str(p) for p in info.value.problems]
    assert found[0].startswith("<dict> annotations[0].position: unknown position 'top'; expected one of: upper_left")
    assert found[1].startswith("<dict> annotations[1].position: expected one of:")


def test_a_material_ambient_without_scene_ambient_warns_once_with_its_line(tmp_path):
    path = tmp_path / "scene.yaml"
    path.write_text("objects:\n  - source: {primitive: sphere}\n    material:\n      model: lambert\n      ambient: 0.3\n"
                    "  - source: {primitive: cube}\n    material: {model: lambert, ambient: 0.2}\n")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        pipeline.load(path)
    assert [str(w.message) for w in caught if w.category is FileWarning] == [
        f"{path}:5 objects[0].material.ambient: has no effect (and in 1 more objects): the scene's ambient light is off "
        "(ambient.intensity is 0); give the file ambient: {intensity: ...} to light it"]
    result = run_cli("validate", str(path))
    assert result.returncode == 0 and result.stderr.splitlines() == [str(caught[0].message)]
    lit = tmp_path / "lit.yaml"
    lit.write_text("ambient: {intensity: 0.2}\n" + path.read_text())
    assert run_cli("validate", str(lit)).stderr == ""
