"""The model ↔ composer contract (pipeline.lighting.base.ModelShader), checked on the GLSL text
of every registered model and light type: each uniform a unit declares is read, each name it
reads is its own, declared, or one the composer provides; and in every composed shader each
``sp_*`` name is declared in the text or set as a uniform, and each uniform set is read."""
from __future__ import annotations

import re

import numpy as np
import pytest

from pipeline.config import load_config
from pipeline.lighting import MODELS, merl
from pipeline.lighting.base import COMPOSER_NAMES
from pipeline.lights import LIGHT_TYPES
from pipeline.shaders.compose import compose
from pipeline.values.spectra import Bands
from tests._brdfs import lambert_table

#: The records every unit may read (pipeline.lighting.shading_point).
RECORDS = {"sp_ShadingPoint", "sp_LightSample"}
_TYPES = r"(?:void|bool|int|float|vec[234]|ivec[234]|mat3|sampler2D|sp_ShadingPoint|sp_LightSample)"
_DECLARED = re.compile(rf"\b{_TYPES}\s+(sp_\w+)(?:\[\d*\])?\s*[(=;,\[]")
_MORE = re.compile(rf"^\s*{_TYPES}\s+sp_\w+\s*=.*$", re.M)  # vec3 sp_a = ..., sp_b = ...;
_DEFINE = re.compile(r"#define\s+(sp_\w+)")
_NAME = re.compile(r"\bsp_\w+")

#: Parameter variants that switch each model's optional terms on and off.
VARIANTS = {
    "lambert": [{}, {"ambient": 0}],
    "phong": [{}, {"specular": 0}, {"metal": True}],
    "blinn_phong": [{}, {"specular": 0}, {"metal": True, "ambient": 0}],
    "gooch": [{}, {"specular": 0.5}],
    "gooch_metal": [{}, {"cool_warm": True}, {"axis": "curvature"}],
    "anisotropic": [{}, {"specular": 0}, {"metal": True}, {"tangent": "u"}],
    "measured": [{}, {"tabulate": {"model": "lambert"}}],
    "unlit": [{}],
}


@pytest.fixture(scope="module")
def table_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("brdf") / "grey.binary"
    merl.write(path, lambert_table([0.5, 0.5, 0.5]))
    return path


def material(name: str, overrides: dict, table_file) -> object:
    spec = {"model": name, **overrides} | ({"file": str(table_file)} if name == "measured" and not overrides else {})
    return load_config({"objects": [{"source": {"primitive": "sphere"}, "material": spec}]}).config.objects[0].material


def declared(text: str) -> set[str]:
    more = {name for line in _MORE.findall(text) for name in re.findall(r",\s*(sp_\w+)\s*=", line)}
    return set(_DECLARED.findall(text)) | set(_DEFINE.findall(text)) | more


def names(text: str) -> set[str]:
    return set(_NAME.findall(text))


def test_every_model_and_light_type_has_variants_here():
    assert set(VARIANTS) == set(MODELS)
    assert set(LIGHT_TYPES) == {"directional", "point", "spot"}  # a new type: add it to LIGHTS below


@pytest.mark.parametrize("name,overrides", [(n, o) for n, vs in VARIANTS.items() for o in vs])
@pytest.mark.parametrize("ambient_on", [True, False])
def test_a_model_unit_reads_only_what_it_declares_and_declares_only_what_it_reads(name, overrides, ambient_on, table_file):
    model = MODELS[name]
    params = material(name, overrides, table_file)
    unit = model.shader(params, "linear", ambient_on)
    text = unit.glsl + " ".join(color for color, _ in unit.terms)
    own = declared(unit.glsl)
    textures = {t.name for t in unit.textures}
    used = names(text)
    assert used - own - set(unit.uniforms) - textures - unit.reads - RECORDS == set(), "read but not declared"
    assert set(unit.uniforms) - used == set(), "declared uniforms the GLSL never reads"
    assert unit.reads - used == set(), "composer names listed in reads but not read"
    assert unit.reads <= set(COMPOSER_NAMES)
    assert ("sp_base" in own) == unit.base
    weights = {weight for _, weight in unit.terms}
    if model.lights == "none":
        assert "sp_light" not in own and not weights
    elif weights:
        assert weights <= own and "sp_light" not in own
    else:
        assert "sp_light" in own
    assert model.shader(params, "display", ambient_on).glsl == unit.glsl, "the GLSL must not depend on the colour space"


LIGHTS = [
    {"type": "directional", "direction": [0, -1, -1]},
    {"type": "point", "position": [2, 2, 2]},
    {"type": "point", "position": [2, 2, 2], "falloff": "inverse_square"},
    {"type": "spot", "position": [2, 2, 2], "direction": [-1, -1, -1], "exponent": 2},
]


def lights(specs: list[dict]):
    return load_config({"lights": specs, "objects": [{"source": {"primitive": "sphere"}}]}).config.lights


@pytest.mark.parametrize("spec", LIGHTS, ids=lambda s: s["type"] + s.get("falloff", ""))
@pytest.mark.parametrize("i", [0, 3])
def test_a_light_unit_reads_its_own_uniforms_and_what_it_declares(spec, i):
    (light,) = lights([spec])
    text = light.glsl(i)
    set_here = set(light.static_uniforms(i, "linear")) | set(light.view_uniforms(i, np.eye(4)))
    assert declared(text) & {f"sp_sample_{i}"} == {f"sp_sample_{i}"}
    assert names(text) - {f"sp_sample_{i}"} - set_here - light.reads - RECORDS == set()
    assert set_here - names(text) == set()
    assert light.reads <= set(COMPOSER_NAMES)


SCENES = [(n, o) for n, vs in VARIANTS.items() for o in vs[:2]]


@pytest.mark.parametrize("name,overrides", SCENES)
@pytest.mark.parametrize("interpolation", ["phong", "gouraud", "flat"])
@pytest.mark.parametrize("color_space", ["linear", "display", "spectral"])
@pytest.mark.parametrize("edges", [False, True], ids=["", "show_edges"])
def test_every_name_a_composed_shader_reads_is_declared_in_it_or_set_as_a_uniform(name, overrides, interpolation,
                                                                                  color_space, edges, table_file):
    model = MODELS[name]
    if interpolation not in model.interpolations:
        pytest.skip(f"{name} allows {model.interpolations}")
    params = material(name, overrides, table_file)
    cfg = load_config({"lights": LIGHTS, "objects": [{"source": {"primitive": "sphere"}}]}).config
    spectral = Bands(9) if color_space == "spectral" else None
    shader = compose(params, list(cfg.lights), cfg.ambient, two_sided=True, interpolation=interpolation,
                     color_space="linear" if spectral else color_space, spectral=spectral, edges=edges)
    text = shader.source
    set_here = set(shader.uniforms) | set(shader.view_uniforms(np.eye(4), parallel=False)) | {t.name for t in shader.textures}
    used = names(text)
    assert used - declared(text) - set_here - RECORDS == set(), "read but neither declared nor set"
    assert set_here - used == set(), "set but never read"
    reads = model.shader(params, "linear", True).reads.union(*(light.reads for light in shader.lights))
    for helper in ("sp_pow", "sp_uplift"):  # emitted only where a unit reads it
        assert (helper in declared(text)) == (helper in reads), helper
