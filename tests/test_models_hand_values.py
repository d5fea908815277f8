"""The float64 references of gooch, gooch_metal, anisotropic and measured against values worked
out by hand from docs/models.md (written out here, not computed by the code under test)."""
import math

import numpy as np
import pytest

from pipeline.lighting import MODELS, merl
from pipeline.lighting.frame import orthonormal_tangent, shading_frame
from pipeline.lighting.gooch_metal import stripe_values
from pipeline.lighting.shading_point import LightSample, ShadingPoint

C = np.array([[0.5, 0.25, 0.1]])  # a linear diffuse colour
Z = np.array([[0.0, 0.0, 1.0]])


def params(model, **values):
    if model in ("gooch", "gooch_metal"):  # the formulas' arithmetic in linear light; display tones: test_gooch_paper.py
        values.setdefault("tone_space", "linear")
    return MODELS[model].Params(model=model, **values)


def surface(n, v=Z, t=None, cd=C):
    n = np.atleast_2d(np.asarray(n, float))
    return ShadingPoint(n=n, p=np.zeros_like(n), v=np.atleast_2d(np.asarray(v, float)), Cd=cd, t=None if t is None else np.atleast_2d(np.asarray(t, float)))


def light(model, p, s, l, E=(1.0, 1.0, 1.0)):
    l = np.atleast_2d(np.asarray(l, float))
    return MODELS[model].reference_light(p, "linear", s, LightSample(l / np.linalg.norm(l), np.atleast_2d(np.asarray(E, float))))


# -- gooch: t = (1 + n·l)/2; k_cool = (0,0,b) + αC = (0.1, 0.05, 0.42); k_warm = (y,y,0) + βC = (0.7, 0.55, 0.06)
@pytest.mark.parametrize("l, expected", [
    ((0, 0, -1), (0.1, 0.05, 0.42)),  # n·l = −1: all cool
    ((1, 0, 0), (0.4, 0.3, 0.24)),  # n·l = 0: half way
    ((0, 0, 1), (0.7, 0.55, 0.06)),  # n·l = 1: all warm
])
def test_gooch_tones(l, expected):
    out = light("gooch", params("gooch"), surface(Z), l, E=(5.0, 5.0, 5.0))  # E plays no part in the tones
    np.testing.assert_allclose(out[0], expected, atol=1e-12)


def test_gooch_highlight_is_white_blinn_and_uses_E():
    p = params("gooch", specular=0.5, shininess=10)
    head_on = light("gooch", p, surface(Z), (0, 0, 1), E=(2.0, 2.0, 2.0))  # n·h = 1: + E·k_s·1
    np.testing.assert_allclose(head_on[0], np.array([0.7, 0.55, 0.06]) + 2.0 * 0.5, atol=1e-12)
    # l at 60° from n in the xz plane, v = n: h at 30°, highlight E·k_s·cos(30°)^10; n·l = 0.5 → t = 0.75
    l = (math.sin(math.radians(60)), 0, math.cos(math.radians(60)))
    tone = 0.75 * np.array([0.7, 0.55, 0.06]) + 0.25 * np.array([0.1, 0.05, 0.42])
    np.testing.assert_allclose(light("gooch", p, surface(Z), l)[0], tone + 0.5 * math.cos(math.radians(30)) ** 10, atol=1e-12)
    behind = light("gooch", p, surface(Z), (0, 0.6, -0.8))  # n·l < 0: tones only
    np.testing.assert_allclose(behind[0], 0.1 * np.array([0.7, 0.55, 0.06]) + 0.9 * np.array([0.1, 0.05, 0.42]), atol=1e-12)


# -- gooch_metal: axis a = z, l = x; n = (cos θ, sin θ, 0) gives φ = θ
def band(theta_deg, seed=0, **extra):
    theta = math.radians(theta_deg)
    s = surface((math.cos(theta), math.sin(theta), 0.0), t=(0, 0, 1))
    return light("gooch_metal", params("gooch_metal", seed=seed, **extra), s, (1, 0, 0))[0]


def test_gooch_metal_stripes():
    s = np.random.default_rng(7).uniform(0, 0.5, 20)  # docs/models.md's recipe, written out
    np.testing.assert_allclose(band(0, seed=7), C[0], atol=1e-12)  # φ = 0: the white stripe
    np.testing.assert_allclose(band(3 * 18, seed=7), s[3] * C[0], atol=1e-12)  # stripe k at φ = 2πk/20
    np.testing.assert_allclose(band(-2 * 18, seed=7), s[18] * C[0], atol=1e-12)  # periodic: −2 ≡ 18
    np.testing.assert_allclose(band(4.5 * 18, seed=7), 0.5 * (s[4] + s[5]) * C[0], atol=1e-12)  # linear between
    np.testing.assert_allclose(band(9, seed=7), 0.5 * (1.0 + s[1]) * C[0], atol=1e-12)
    assert np.array_equal(stripe_values(7)[1:], s[1:]) and stripe_values(7)[0] == 1.0


def test_gooch_metal_ignores_the_axis_part_and_cool_warm_uses_gooch():
    # n and l tilted out of the plane ⊥ a: only their a-free parts count
    s = surface(np.array([0.0, 0.6, 0.8]), t=(0, 0, 1))
    out = light("gooch_metal", params("gooch_metal", seed=3), s, (0, 0.3, 0.9))  # both project onto +y: φ = 0
    np.testing.assert_allclose(out[0], C[0], atol=1e-12)
    warm = light("gooch_metal", params("gooch_metal", cool_warm=True), surface(Z, t=(1, 0, 0)), (0, 0, 1))
    np.testing.assert_allclose(warm[0], np.array([0.4, 0.4, 0.0]) + 0.6 * C[0], atol=1e-12)  # t = 1, s = 1


# -- anisotropic (Ward): n = z, t = x
def ward(l, v, **extra):
    p = params("anisotropic", diffuse=0.8, specular=0.5, specular_color=[1, 1, 1], **extra)
    s = shading_frame(surface(Z, v=np.asarray(v, float) / np.linalg.norm(v), t=(1, 0, 0)))  # the composer's frame: t, b = n × t
    return light("anisotropic", p, s, l)[0]


def test_ward_at_the_mirror_direction():
    # l = v = n: h = (0, 0, 2), exponent 0, w = 1/(4 α_x α_y); R = E·1·(k_d C + k_s·w)
    np.testing.assert_allclose(ward((0, 0, 1), (0, 0, 1)), 0.8 * C[0] + 0.5 / (4 * 0.1 * 0.3), rtol=1e-12)


def test_ward_is_elongated_along_b():
    # l tilted by 20° along t (x) or along b (y), v = n: h = (sin, 0, 1 + cos) or (0, sin, 1 + cos)
    s, c = math.sin(math.radians(20)), math.cos(math.radians(20))
    denominator = 4 * 0.1 * 0.3 * math.sqrt(c * 1.0)
    along_t = math.exp(-((s / 0.1) ** 2) / (1 + c) ** 2) / denominator
    along_b = math.exp(-((s / 0.3) ** 2) / (1 + c) ** 2) / denominator
    np.testing.assert_allclose(ward((s, 0, c), (0, 0, 1)), c * (0.8 * C[0] + 0.5 * along_t), rtol=1e-12)
    np.testing.assert_allclose(ward((0, s, c), (0, 0, 1)), c * (0.8 * C[0] + 0.5 * along_b), rtol=1e-12)
    assert along_b > 5 * along_t  # rougher along b: a highlight stretched across the tangent


@pytest.mark.parametrize("nv", [1e-3, 1e-9, 1e-15])
def test_ward_grazing_view_stays_finite_and_on_the_formula(nv):
    v = (math.sqrt(1 - nv * nv), 0.0, nv)
    l = (0, 0, 1)
    out = ward(l, v)
    h = np.array(l) + np.array(v)
    w = math.exp(-((h[0] / 0.1) ** 2) / h[2] ** 2) / (4 * 0.1 * 0.3 * math.sqrt(nv))
    assert np.isfinite(out).all()
    np.testing.assert_allclose(out, 0.8 * C[0] + 0.5 * w, rtol=1e-9)


def test_ward_is_zero_below_either_horizon_and_picks_a_tangent_when_t_is_normal():
    assert np.array_equal(ward((0, 0, -1), (0, 0, 1)), np.zeros(3))  # n·l < 0
    np.testing.assert_allclose(ward((0, 0, 1), (0, 0.6, -0.8)), 0.8 * C[0], atol=1e-15)  # n·v < 0: no lobe
    p = params("anisotropic", specular=0.5)
    out = light("anisotropic", p, shading_frame(surface(Z, t=(0, 0, 1))), (0, 0, 1))  # t ∥ n: the frame's fallback tangent, still finite
    assert np.isfinite(out).all() and out[0, 0] > 0


# -- measured: MERL layout and lookup
def test_merl_entries_read_back_at_known_indices(tmp_path):
    table = np.zeros((90, 90, 180, 3))
    for (ih, idd, ip), value in {(0, 0, 0): 0.25, (3, 7, 11): 0.5, (89, 89, 179): 2.0, (45, 10, 90): 1.0}.items():
        table[ih, idd, ip] = value * np.array([1.0, 2.0, 3.0])
    path = tmp_path / "t.binary"
    merl.write(path, table)
    raw = np.fromfile(path, dtype="<f8", offset=12)
    # entry φ_d + 180·θ_d + 16200·θ_h of the red block, scaled by 1/1500 on reading
    assert raw[11 + 180 * 7 + 16200 * 3] == pytest.approx(0.5 * 1500)
    assert raw[1458000 + 179 + 180 * 89 + 16200 * 89] == pytest.approx(2.0 * 2.0 * 1500 / 1.15)
    np.testing.assert_allclose(merl.read(path), table, rtol=1e-15)


def _brdfread_half_diff(l, v):
    """BRDFRead.cpp's std_coords_to_half_diff_coords, ported literally (n = z, fixed binormal y)."""
    def rotate(vec, axis, angle):
        return vec * math.cos(angle) + axis * np.dot(axis, vec) * (1 - math.cos(angle)) + np.cross(axis, vec) * math.sin(angle)
    half = (l + v) / np.linalg.norm(l + v)
    theta_h, phi_h = math.acos(half[2]), math.atan2(half[1], half[0])
    temp = rotate(l, np.array([0.0, 0, 1]), -phi_h)
    diff = rotate(temp, np.array([0.0, 1, 0]), -theta_h)
    return theta_h, math.acos(diff[2]), math.atan2(diff[1], diff[0])


def test_half_diff_angles_match_brdfread():
    rng = np.random.default_rng(1)
    for _ in range(200):
        l, v = (x / np.linalg.norm(x) for x in np.abs(rng.normal(size=(2, 3))) * [[rng.choice([-1, 1]), rng.choice([-1, 1]), 1]])
        th, td, pd = merl.half_diff_angles(Z, l[None], v[None])
        eh, ed, ep = _brdfread_half_diff(l, v)
        assert th[0] == pytest.approx(eh, abs=1e-9) and td[0] == pytest.approx(ed, abs=1e-9)
        assert pd[0] == pytest.approx(ep + math.pi if ep < 0 else ep, abs=1e-9)  # BRDFRead's fold, not mod π


def test_theta_d_dependent_table_is_looked_up_by_the_difference_angle():
    table = np.zeros((90, 90, 180, 3))
    table[..., 0] = np.arange(90)[None, :, None]  # red = θ_d bin
    table[..., 1] = np.arange(90)[:, None, None]  # green = θ_h bin
    table[..., 2] = np.arange(180)[None, None, :]  # blue = φ_d bin
    for theta_i, theta_o, phi in ((31, 29.5, 177), (12, 61, 170), (47, 43, 95), (71, 22, 138), (5, 80, 200)):
        ti, to, pr = map(math.radians, (theta_i, theta_o, phi))
        l = np.array([math.sin(ti), 0, math.cos(ti)])
        v = np.array([math.sin(to) * math.cos(pr), math.sin(to) * math.sin(pr), math.cos(to)])
        eh, ed, ep = _brdfread_half_diff(l, v)
        expected = [min(int(ed / (math.pi / 2) * 90), 89), min(int(math.sqrt(eh / (math.pi / 2)) * 90), 89),
                    min(int((ep + math.pi if ep < 0 else ep) / math.pi * 180), 179)]
        assert list(merl.lookup(table, Z, l[None], v[None])[0]) == expected


def test_a_table_of_c_over_pi_is_lambert():
    table = np.broadcast_to(C[0] / math.pi, (90, 90, 180, 3))
    p = params("lambert", ambient=0)
    for l in ((0, 0, 1), (0.6, 0, 0.8), (0.2, -0.9, 0.3)):
        l = np.array(l) / np.linalg.norm(l)
        f = merl.lookup(table, Z, l[None], Z)
        np.testing.assert_allclose(math.pi * f[0] * l[2], C[0] * l[2], rtol=1e-12)
        lam = MODELS["lambert"].reference_light(p, "linear", surface(Z), LightSample(l[None], np.ones((1, 3))))
        np.testing.assert_allclose(lam[0], C[0] * l[2], rtol=1e-12)


def test_the_reference_frame_falls_back_to_the_world_axis_least_aligned_with_n():
    """``t ∥ n``: ``t = n × a``, ``a`` the world axis least aligned with ``n`` (x before y on a tie);
    otherwise ``t``'s part across ``n``, normalised. Values by hand."""
    tilted = np.array([0.3, 0.2, 0.93]) / np.linalg.norm([0.3, 0.2, 0.93])  # least aligned: y
    tie = np.array([2.0, 1.0, 1.0]) / np.sqrt(6)  # y and z equally aligned: y, the first
    n = np.array([[0.0, 0.0, 1.0], tilted, tie, [0.0, 0.0, 1.0], [0.0, 0.0, 1.0]])
    t = np.array([[0.0, 0.0, 2.0], tilted, tie, [1.0, 0.0, 1.0], [0.005, 0.0, 1.0]])  # the last: 0.5 % off n, kept
    expected = [[0.0, 1.0, 0.0], np.array([-0.93, 0.0, 0.3]) / np.hypot(0.93, 0.3), np.array([-1.0, 0.0, 2.0]) / np.sqrt(5),
                [1.0, 0.0, 0.0], [1.0, 0.0, 0.0]]
    np.testing.assert_allclose(orthonormal_tangent(n, t), expected, atol=1e-12)
