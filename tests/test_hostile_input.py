"""Pipeline files and Python values that once gave tracebacks, ran away or rendered wrong:
each is now a located error, or does what its user meant."""
from __future__ import annotations

import time

import numpy as np
import pytest
import pyvista as pv

import pipeline
from pipeline import PipelineError
from pipeline.config.schema import json_schema
from tests.conftest import run_cli


def problems_of(spec) -> list[str]:
    with pytest.raises(PipelineError) as info:
        pipeline.load(spec)
    return [str(p) for p in info.value.problems]


def write(tmp_path, text: str):
    path = tmp_path / "scene.yaml"
    path.write_text(text)
    return path


SPHERE = "objects:\n  - source: {primitive: sphere}\n"


def billion_laughs() -> str:
    text = 'a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]\n'
    for prev, name in zip("abcdefgh", "bcdefghi"):
        text += f"{name}: &{name} [" + ", ".join([f"*{prev}"] * 9) + "]\n"
    return text + "objects:\n  - source: {primitive: sphere}\n    material: {model: lambert, color: *i}\n"


def test_billion_laughs_is_refused_at_once(tmp_path):
    path = write(tmp_path, billion_laughs())
    start = time.perf_counter()
    assert problems_of(path) == [f"{path}:1: its aliases expand to more than 100000 values"]
    assert time.perf_counter() - start < 2


def test_a_huge_value_is_quoted_short():
    shared = ["lol"] * 9
    for _ in range(8):
        shared = [shared] * 9  # 4e8 strings when printed in full; shared, so cheap to hold
    (found,) = problems_of({"objects": [{"source": {"primitive": "sphere"}, "material": {"model": "lambert", "color": shared}}]})
    assert found.startswith("<dict> objects[0].material.color: ") and len(found) < 250
    (found,) = problems_of({"objects": [{"source": {"primitive": "sphere"}, "x" * 10_000: 1}]})
    assert len(found) < 400 and "..." in found  # the path, the key quoted, and the keys allowed


def test_merge_keys_load(tmp_path):
    path = write(tmp_path, """\
objects:
  - &base {source: {primitive: sphere}, material: {model: lambert, color: red}}
  - {<<: *base, transform: {translate: [3, 0, 0]}}
  - {<<: *base, material: {model: unlit}}
""")
    scene = pipeline.load(path)
    assert [o.config.material.model for o in scene.objects] == ["lambert", "lambert", "unlit"]
    assert scene.objects[1].mesh.center[0] == pytest.approx(3.0)


@pytest.mark.parametrize("text, line, message", [
    ("? [a, b]\n: 1\n" + SPHERE, 1, "keys must be strings, got a sequence"),
    ("1: 2\n" + SPHERE, 1, "keys must be strings, got '1' (read as int; quote it)"),
    (SPHERE + "    material: {model: lambert, 3: 4}\n", 3, "keys must be strings, got '3' (read as int; quote it)"),
    ("objects: " + "[" * 900 + "]" * 900 + "\n", 1, "nested deeper than 64 levels"),
    (SPHERE + "    x: " + "{a: " * 900 + "1" + "}" * 900 + "\n", 3, "nested deeper than 64 levels"),
])
def test_yaml_a_pipeline_file_cannot_be(tmp_path, text, line, message):
    path = write(tmp_path, text)
    assert problems_of(path) == [f"{path}:{line}: {message}"]


def test_a_control_character_is_one_located_line(tmp_path):
    path = tmp_path / "scene.yaml"
    path.write_bytes(b"objects:\n  - a\x07\n")
    assert problems_of(path) == [f"{path}:2: not valid YAML: character U+0007 is not allowed (special characters are not allowed)"]


def test_deep_nesting_through_the_command_exits_2(tmp_path):
    path = write(tmp_path, "objects: " + "[" * 900 + "]" * 900 + "\n")
    result = run_cli("validate", path)
    assert result.returncode == 2 and result.stderr == f"{path}:1: nested deeper than 64 levels\n"


@pytest.mark.parametrize("spec", [None, 3, ["objects"], b"scene.yaml"])
def test_load_of_what_is_not_a_file_or_mapping(spec):
    assert problems_of(spec) == [f"pipeline.load: expected a pipeline file's path or a mapping, got {type(spec).__name__}"]


def test_a_mapping_that_contains_itself():
    spec = {"objects": []}
    spec["objects"].append(spec)
    assert problems_of(spec) == ["<dict>: nested deeper than 64 levels (or contains itself)"]


@pytest.mark.parametrize("transform, message", [
    ({"scale": [1e-300, 1, 1]}, "scale: scale components must be between 1e-06 and 1e+06 in size, got [1e-300, 1.0, 1.0]"),
    ({"scale": [1e200, 1, 1]}, "scale: components must be within ±1e+15, got [1e+200, 1.0, 1.0]"),
    ({"translate": [1e200, 0, 0]}, "translate: components must be within ±1e+15, got [1e+200, 0.0, 0.0]"),
])
def test_transforms_out_of_range(transform, message):
    found = problems_of({"objects": [{"source": {"primitive": "sphere"}, "transform": transform}]})
    assert found == [f"<dict> objects[0].transform.{message}"]


def test_a_mesh_carried_out_of_range_by_its_transform(tmp_path):
    mesh = pv.Icosphere(radius=1e12)
    mesh.save(tmp_path / "big.vtp")
    found = problems_of({"objects": [{"source": {"file": str(tmp_path / "big.vtp")}, "transform": {"scale": [1e6, 1e6, 1e6]}}]})
    assert found == ["<dict> objects[0].transform: the mesh reaches coordinate 1e+18; coordinates must be within ±1e+15"]


def render(lights, source=None):
    return pipeline.load({
        "render": {"size": [64, 48], "background": "black"},
        "lights": lights,
        "objects": [{"source": source or {"primitive": "sphere"}}],
    }).render()


@pytest.mark.parametrize("huge, plain", [([1e308, 1e308, 1e308], [1, 1, 1]), ([-5e-324, 0, -5e-324], [-1, 0, -1])])
def test_light_directions_of_any_size_mean_their_direction(huge, plain):
    """[1e308, ...] overflowed its norm (a black image); denormals underflowed it."""
    image = render([{"type": "directional", "direction": huge}])
    assert image.max() > 100
    assert np.array_equal(image, render([{"type": "directional", "direction": plain}]))


def test_a_cylinder_along_a_denormal_direction_is_along_x():
    lights = [{"type": "directional", "direction": [0, 0, -1]}]
    tiny = render(lights, {"primitive": "cylinder", "direction": [5e-324, 0, 0]})
    assert np.array_equal(tiny, render(lights, {"primitive": "cylinder", "direction": [1, 0, 0]}))


def test_numpy_values_are_accepted_as_python_numbers():
    spec = {
        "render": {"size": np.array([64, 48]), "background": "black"},
        "lights": [{"type": "directional", "direction": np.array([-1.0, -1, -1])}],
        "objects": [{
            "source": {"primitive": "sphere", "radius": np.float32(1.0), "resolution": np.int64(40)},
            "transform": {"translate": np.zeros(3)},
            "material": {"model": "phong", "color": np.array([0.8, 0.5, 0.2]), "shininess": np.int32(20),
                         "specular": np.float64(0.5)},
        }],
    }
    plain = {
        "render": {"size": [64, 48], "background": "black"},
        "lights": [{"type": "directional", "direction": [-1, -1, -1]}],
        "objects": [{"source": {"primitive": "sphere", "radius": 1.0, "resolution": 40},
                     "material": {"model": "phong", "color": [0.8, 0.5, 0.2], "shininess": 20, "specular": 0.5}}],
    }
    assert np.array_equal(pipeline.load(spec).render(), pipeline.load(plain).render())


def test_apply_material_takes_numpy_values():
    pl = pv.Plotter(off_screen=True, window_size=(40, 30))
    actor = pl.add_mesh(pv.Sphere(), smooth_shading=True)
    binding = pipeline.apply_material(actor, {"model": "lambert", "color": np.array([1.0, 0.5, 0.0]), "diffuse": np.float32(0.5)})
    assert binding.shader.uniforms["sp_kd"] == 0.5
    pl.close()


@pytest.fixture(scope="module")
def small_scene():
    return pipeline.load({"objects": [{"source": {"primitive": "sphere"}}]})


@pytest.mark.parametrize("size", [(0, 0), (-5, 10), (10**9, 10), (1.5, 2), "64x48", (64,), (None, None)])
def test_render_sizes_that_cannot_be(small_scene, size):
    with pytest.raises(PipelineError, match=r"^Scene size: expected \(width, height\) in pixels, each 1..16384, got "):
        small_scene.render(size)


def test_render_size_takes_numpy_integers(small_scene):
    assert small_scene.render((np.int64(20), np.int32(10))).shape == (10, 20, 3)


def test_apply_material_on_a_line_actor_is_one_clear_error():
    pl = pv.Plotter(off_screen=True, window_size=(40, 30))
    for mesh, kwargs in ((pv.Line(), {}), (pv.Sphere() + pv.Line(), {}), (pv.Sphere(), {"style": "wireframe"})):
        actor = pl.add_mesh(mesh, **kwargs)
        with pytest.raises(PipelineError) as info:
            pipeline.apply_material(actor, {"model": "phong"}, renderer=pl)
        (problem,) = info.value.problems
        assert str(problem).startswith("apply_material actor: this actor draws ") and (
            "add it with render_lines_as_tubes=True" in str(problem) or "shadepipe shades one kind a mesh" in str(problem))
    pl.close()


def test_schema_defaults_are_written_as_a_user_writes_them():
    schema = json_schema()
    assert schema["$defs"]["ObjectConfig"]["properties"]["edges"]["default"]["color"] == "black"
    result = run_cli("schema")
    assert result.returncode == 0 and result.stderr == ""
    import jsonschema

    jsonschema.Draft202012Validator.check_schema(schema)
    for name, definition in schema["$defs"].items():  # every default is valid where it stands
        for field, prop in definition.get("properties", {}).items():
            if "default" in prop and prop["default"] is not None:
                sub = dict(prop, **{"$defs": schema["$defs"]})  # checked above, as part of the whole
                jsonschema.Draft202012Validator(sub).validate(prop["default"])


def test_render_output_must_be_png():
    assert problems_of({"render": {"output": "x.txt"}, "objects": [{"source": {"primitive": "sphere"}}]}) == [
        "<dict> render.output: the output must be a .png file, got 'x.txt'"
    ]
