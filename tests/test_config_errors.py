"""Bad pipeline files: every problem reported at once, by file, line and field path."""
import textwrap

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


def write(tmp_path, text: str, name="scene.yaml"):
    path = tmp_path / name
    path.write_text(textwrap.dedent(text))
    return path


def test_all_problems_with_lines_and_paths(tmp_path):
    path = write(tmp_path, """\
        version: 1
        render:
          size: [640, 0]
        objects:
          - source: {primitive: sphere}
            material:
              model: blinn_phong
              shininess: -1
              specularity: 2
          - source: {primitive: teapot}
        """)
    found = problems_of(path)
    assert f"{path}:3 render.size[1]: must be >= 1, got 0" in found
    assert f"{path}:8 objects[0].material.shininess: must be >= 0.0, got -1" in found
    assert any(p.startswith(f"{path}:9 objects[0].material.specularity: unknown key") and "shininess" in p for p in found)
    assert any(p.startswith(f"{path}:10 objects[1].source:") and "sphere" in p for p in found)
    assert len(found) == 4


@pytest.mark.parametrize("patch, expected", [
    ({"lights": [{"type": "laser"}]}, "lights[0]: unknown light type 'laser'; choose from directional, point, spot"),
    ({"lights": [{"type": "point", "position": [0, 0, 1], "falloff": "cubic"}]}, "lights[0].falloff: expected 'none', 'inverse' or 'inverse_square'"),
    ({"lights": [{"type": "directional", "direction": [0, 0, 0]}]}, "lights[0].direction: must not be the zero vector"),
    ({"lights": [{"type": "directional", "direction": [0, 0, -1], "intensity": float("nan")}]}, "lights[0].intensity: must be a finite number"),
    ({"render": {"color_space": "srgb"}}, "render.color_space: expected 'linear' or 'display'"),
    ({"camera": {"view_angle": 0}}, "camera.view_angle: must be > 0"),
    ({"objects": []}, "objects: a scene needs at least one object"),
    ({"version": 2}, "version: expected 1"),
    ({"colour": "red"}, "colour: unknown key 'colour'; expected one of: version, render, camera"),
])
def test_one_bad_field(patch, expected):
    spec = {"objects": [{"source": {"primitive": "cube"}}]}
    spec.update(patch)
    found = problems_of(spec)
    assert any(p.startswith(f"<dict> {expected}") for p in found), found


@pytest.mark.parametrize("material, expected", [
    ({"model": "measured", "file": "nope.binary"}, "measured BRDF file not found"),
    ({"model": "anisotropic", "roughness": [0, 0.2]}, "roughness values must be in [0.0001, 10]"),
    ({"model": "anisotropic", "tangent": "w"}, "expected a vector [x, y, z] or one of u, v, curvature, got 'w'"),
    ({"model": "gooch_metal", "axis": [0, 0, 0]}, "must not be the zero vector"),
    ({"model": "toon"}, "unknown model 'toon'; choose from lambert, phong, blinn_phong, gooch, gooch_metal, anisotropic, measured, unlit"),
    ({"color": "red"}, "a material needs 'model'"),
    ({"model": "lambert", "color": "reddish"}, "unknown colour 'reddish'"),
    ({"model": "phong", "metal": True, "specular_color": "red"}, "either metal: true or specular_color"),
])
def test_bad_materials(material, expected):
    found = problems_of({"objects": [{"source": {"primitive": "cube"}, "material": material}]})
    assert any(p.startswith("<dict> objects[0].material") and expected in p for p in found), found


def test_unknown_and_duplicate_light_names():
    found = problems_of({
        "lights": [{"name": "a", "type": "directional", "direction": [0, 0, -1]},
                   {"name": "a", "type": "directional", "direction": [0, 1, -1]}],
        "objects": [{"source": {"primitive": "cube"}, "lights": ["a", "b"]}],
    })
    assert "<dict> lights[0].name: light name 'a' is used twice" in found
    assert "<dict> objects[0].lights[1]: unknown light 'b'; lights named in this file: a" in found


def test_yaml_syntax_error_has_line(tmp_path):
    path = write(tmp_path, "objects:\n  - source: {primitive: sphere\n")
    (found,) = problems_of(path)
    assert found.startswith(f"{path}:") and "not valid YAML" in found


def test_duplicate_key_is_an_error(tmp_path):
    path = write(tmp_path, "objects: []\nobjects:\n  - source: {primitive: cube}\n")
    (found,) = problems_of(path)
    assert f"{path}:2" in found and "duplicate key 'objects'" in found


def test_missing_pipeline_file(tmp_path):
    assert problems_of(tmp_path / "nope.yaml") == [f"{tmp_path / 'nope.yaml'}: pipeline file not found"]


def test_mesh_file_problems(tmp_path):
    (tmp_path / "empty.ply").write_text("ply\nformat ascii 1.0\nelement vertex 0\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n")
    (tmp_path / "garbage.stl").write_bytes(b"\x00\x01 not a mesh")
    bad = pv.Sphere()
    bad.points[3] = [np.nan, 0, 0]
    bad.points[7] = [np.inf, 0, 0]
    bad.save(tmp_path / "nan.vtp")
    path = write(tmp_path, """\
        objects:
          - source: {file: missing.ply}
          - source: {file: empty.ply}
          - source: {file: garbage.stl}
          - source: {file: nan.vtp}
          - source: {file: notes.txt}
        """)
    found = problems_of(path)
    assert found[0].startswith(f"{path}:2 objects[0].source: mesh file not found: ")
    assert found[1].startswith(f"{path}:3 objects[1].source:")
    assert "empty" in found[1] or "cannot read" in found[1]
    assert found[2].startswith(f"{path}:4 objects[2].source:")
    assert found[3] == f"{path}:5 objects[3].source: the mesh has 2 point(s) with non-finite coordinates"
    assert found[4].startswith(f"{path}:6 objects[4].source: unsupported mesh format '.txt'")


def test_json_is_accepted(tmp_path):
    path = write(tmp_path, '{"objects": [{"source": {"primitive": "cube", "size": 2}}]}', "scene.json")
    assert pipeline.load(path).objects[0].mesh.bounds[1] == pytest.approx(1.0)


def test_json_schema_describes_the_file():
    schema = json_schema()
    assert set(schema["properties"]) == {"version", "render", "camera", "ambient", "lights", "objects", "annotations"}
    assert schema["$defs"]["AmbientConfig"]["properties"]["color"]["default"] == "white"
    assert schema["$defs"]["RenderConfig"]["additionalProperties"] is False


def test_link_errors_are_reported_beside_field_errors():
    found = problems_of({
        "lights": [{"name": "key", "type": "directional", "direction": [0, 0, -1]}],
        "objects": [{"source": {"primitive": "cube"}, "lights": ["nothere"], "material": {"model": "lambert", "diffuse": -1}}],
    })
    assert "<dict> objects[0].material.diffuse: must be >= 0.0, got -1" in found
    assert "<dict> objects[0].lights[0]: unknown light 'nothere'; lights named in this file: key" in found


def test_strict_values_and_yaml_exponents(tmp_path):
    path = write(tmp_path, """\
        version: true
        camera: {position: [0, 0, 5e0]}
        objects:
          - source: {primitive: sphere, radius: "0.5"}
            two_sided: "yes"
            filters: [{clean: {tolerance: 1e-6}}]
        """)
    found = problems_of(path)
    assert any(p.startswith(f"{path}:1 version: expected 1") for p in found)
    assert f"{path}:4 objects[0].source.radius: must be a valid number, got '0.5'" in found
    assert f"{path}:5 objects[0].two_sided: must be a valid boolean, got 'yes'" in found
    assert len(found) == 3  # 5e0 and 1e-6 are numbers, as in YAML 1.2 and JSON


def test_source_with_file_and_primitive_says_which_key_is_extra():
    found = problems_of({"objects": [{"source": {"file": "x.ply", "primitive": "sphere"}}]})
    assert found == ["<dict> objects[0].source.primitive: unknown key 'primitive'; expected one of: file, package"]


def test_recursive_yaml_alias_is_an_error_not_a_crash(tmp_path):
    path = write(tmp_path, "a: &a [*a]\nobjects:\n  - source: {primitive: sphere}\n")
    assert problems_of(path) == [f"{path}:1 a: unknown key 'a'; expected one of: version, render, camera, ambient, lights, objects, annotations"]


def test_filter_errors_name_the_filter_entry(tmp_path):
    path = write(tmp_path, """\
        objects:
          - source: {primitive: sphere}
            filters:
              - normals: {}
              - clean: {tolerance: 1000}
        """)
    (found,) = problems_of(path)
    assert found.startswith(f"{path}:5 objects[0].filters[1].clean: clean tolerance 1000 is not smaller than the mesh")


def test_bad_face_indices_and_all_degenerate_faces_are_input_errors(tmp_path):
    (tmp_path / "badidx.ply").write_text(
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n")
    (tmp_path / "flat.obj").write_text("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n")
    path = write(tmp_path, "objects:\n  - source: {file: badidx.ply}\n  - source: {file: flat.obj}\n")
    assert problems_of(path) == [
        f"{path}:2 objects[0].source: cannot read mesh file {tmp_path / 'badidx.ply'}: "
        "1 face corner(s) refer to points that do not exist (the file has 3 points)",
        f"{path}:3 objects[1].source: all 1 faces of the mesh have zero area",
    ]


def test_missing_package_is_an_input_error():
    (found,) = problems_of({"objects": [{"source": {"file": "x.ply", "package": "no_such_pkg"}}]})
    assert found == "<dict> objects[0].source: package 'no_such_pkg' is not installed (or is not a package)"
    (found,) = problems_of({"objects": [{"source": {"file": "x.ply", "package": "no_such_pkg.sub"}}]})  # never imported
    assert found == "<dict> objects[0].source: package 'no_such_pkg.sub' is not a top-level package name (like pyvista); " \
                    "submodules are not looked into (finding one imports its parents)"


def test_a_value_where_a_mapping_belongs_names_the_keys_not_a_class(tmp_path):
    path = tmp_path / "scene.yaml"
    path.write_text("version: 1\nrender: {spectral: 31}\nobjects: [{source: {primitive: sphere}}]\n")
    result = run_cli("validate", path)
    assert result.returncode == 2
    assert result.stderr.strip() == f"{path}:2 render.spectral: must be a mapping of bands, range, got 31"
