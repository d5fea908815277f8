"""measured: {tabulate: MATERIAL}: an analytic material in MERL's bins, instead of a file."""
from __future__ import annotations

import numpy as np
import pytest

import pipeline
from pipeline.lighting import merl
from pipeline.values.colors import srgb_to_linear


def material(spec: dict):
    return pipeline.load({"objects": [{"source": {"primitive": "sphere"}, "material": spec}]}).objects[0].config.material


def test_a_tabulated_lambert_is_its_albedo_over_pi_in_every_bin_above_the_surface():
    params = material({"model": "measured", "tabulate": {"model": "lambert", "color": [0.8, 0.4, 0.2], "diffuse": 0.9}})
    table = params.table()
    l, v = merl.bin_centres()
    above = (l[..., 2] > 0) & (v[..., 2] > 0)
    expected = 0.9 * srgb_to_linear([0.8, 0.4, 0.2]) / np.pi
    assert table.shape == (90, 90, 180, 3)
    assert np.allclose(table[above], expected, rtol=1e-12, atol=0)
    assert np.all(table[~above] == 0)


def test_a_tabulated_blinn_phong_is_its_formula_over_pi_cos_at_every_bin_centre():
    """f = (k_d·C_d + k_s·C_s·(n·h)^p) / π, the specular part divided by n·l as R = E·π·f·(n·l) needs."""
    params = material({"model": "measured", "tabulate": {"model": "blinn_phong", "color": [0.5, 0.6, 0.7], "diffuse": 0.4,
                                                           "specular": 0.7, "shininess": 40}})
    l, v = merl.bin_centres()
    h = (l + v) / np.linalg.norm(l + v, axis=-1, keepdims=True)
    above = (l[..., 2] > 0) & (v[..., 2] > 0)
    expected = (0.4 * srgb_to_linear([0.5, 0.6, 0.7]) + 0.7 * h[..., 2:3] ** 40 / l[..., 2:3].clip(1e-300)) / np.pi
    assert np.allclose(params.table()[above], expected[above], rtol=1e-9, atol=0)


def test_the_tabulated_example_renders_like_its_analytic_twin():
    """configs/measured_vs_analytic.yaml: the two spheres' mean colours, measured 0.3–0.4 levels
    apart (the binning, and the viewer's slightly different angle on each), within 1 level."""
    image = pipeline.load("configs/measured_vs_analytic.yaml").render((640, 320)).astype(float)
    drawn = np.any(image != [0x20, 0x24, 0x28], axis=2)
    left, right = drawn.copy(), drawn.copy()
    left[:, 320:], right[:, :320] = False, False
    assert left.sum() == right.sum() > 10_000
    assert np.abs(image[left].mean(axis=0) - image[right].mean(axis=0)).max() < 1.0


@pytest.mark.parametrize("spec,message", [
    ({"model": "measured"}, "objects[0].material: give the table as file: PATH"),
    ({"model": "measured", "tabulate": {"model": "anisotropic", "roughness": [0.1, 0.3]}},
     "objects[0].material.tabulate: MERL tables are isotropic: roughness must be [α, α], got [0.1, 0.3]"),
    ({"model": "measured", "tabulate": {"model": "lambert", "color": {"array": "z"}}},
     "objects[0].material.tabulate: a tabulated material needs one colour, not a colormap"),
    ({"model": "measured", "tabulate": {"model": "gooch"}}, "objects[0].material.tabulate: expected one of 'lambert'"),
])
def test_what_cannot_be_tabulated_is_a_located_error(spec, message):
    with pytest.raises(pipeline.PipelineError) as err:
        material(spec)
    assert message in str(err.value)


def test_tabulated_entries_are_the_formula_at_bin_centres_built_by_hand():
    """Each bin's centre rebuilt here from MERL's convention, not from merl.bin_centres: θ_h =
    ((i_h + ½)/90)²·π/2, θ_d = (i_d + ½)/90·π/2, φ_d = (i_p + ½)/180·π; ``l`` is the difference
    vector turned by θ_h about y (φ_h = 0), ``v`` its mirror about ``h``."""
    params = material({"model": "measured", "tabulate": {"model": "blinn_phong", "color": [0.5, 0.6, 0.7], "diffuse": 0.4,
                                                           "specular": 0.7, "shininess": 40}})
    table = params.table()
    rng = np.random.default_rng(3)
    checked = 0
    for ih, idd, ip in zip(rng.integers(0, 90, 400), rng.integers(0, 90, 400), rng.integers(0, 180, 400)):
        th, td, pd = ((ih + 0.5) / 90) ** 2 * np.pi / 2, (idd + 0.5) / 90 * np.pi / 2, (ip + 0.5) / 180 * np.pi
        d = np.array([np.sin(td) * np.cos(pd), np.sin(td) * np.sin(pd), np.cos(td)])
        l = np.array([d[0] * np.cos(th) + d[2] * np.sin(th), d[1], -d[0] * np.sin(th) + d[2] * np.cos(th)])
        h = np.array([np.sin(th), 0.0, np.cos(th)])
        v = 2 * (h @ l) * h - l
        if l[2] <= 1e-3 or v[2] <= 1e-3:
            continue
        expected = (0.4 * srgb_to_linear([0.5, 0.6, 0.7]) + 0.7 * h[2] ** 40 / l[2]) / np.pi
        np.testing.assert_allclose(table[ih, idd, ip], expected, rtol=1e-9)
        checked += 1
    assert checked > 100
