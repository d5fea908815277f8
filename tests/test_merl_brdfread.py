"""MERL lookups against a literal port of BRDFRead.cpp (``brdfread_bins`` in tests/_brdfs.py): the
float64 reference, the lobe and the GLSL pick the port's (θ_h, θ_d, φ_d) bins, φ_d = π in
the plane of incidence included (bin 179, docs/models.md#measured; the old ``mod π`` put it in bin 0).

The port is exact where its arithmetic is: both directions given at φ = 0 (sin 0 = 0). Given
one at φ = π it meets ``sin(π) = 1.2e-16`` and in the plane of incidence lands in the other
end bin (0 for 179) on that rounding alone, so the in-plane checks give both directions on the
same side of the normal; off the plane every direction pair is compared.
"""
import math

import numpy as np
import pytest

import pipeline
from pipeline.analysis.lobe import lobe
from pipeline.lighting import merl
from tests._brdfs import brdfread_bins

Z = np.array([[0.0, 0.0, 1.0]])


def ours(l, v):
    return tuple(int(b[0]) for b in merl.bins(*merl.half_diff_angles(Z, l[None], v[None])))


def on_a_boundary(l, v) -> bool:
    """Whether θ_h or θ_d lies within 1e-7 of a bin's edge, where float64 rounding of two
    different sums decides the bin (the sweeps below step by non-integer degrees, yet
    (θo − θi)/2 can land on one)."""
    th, td, _ = merl.half_diff_angles(Z, l[None], v[None])
    edges = np.array([90 * math.sqrt(th[0] / (math.pi / 2)), 90 * td[0] / (math.pi / 2)])
    return bool(np.any(np.abs(edges - np.round(edges)) < 1e-7))


def direction(theta, phi=0.0):
    return np.array([math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi), math.cos(theta)])


def test_the_reference_picks_brdfreads_bins_in_the_plane_of_incidence():
    """θi, θo both on one side of n, off the bins' edges: all three bins equal (φ_d = π, bin
    179, in about half of them; the old fold put those in bin 0)."""
    ends = {0: 0, 179: 0}
    for ti in np.radians(np.arange(0.13, 90, 1.01)):
        for to in np.radians(np.arange(0.23, 90, 1.03)):
            if on_a_boundary(direction(ti), direction(to)):
                continue
            expected = brdfread_bins(ti, 0.0, to, 0.0)
            assert ours(direction(ti), direction(to)) == expected, (math.degrees(ti), math.degrees(to))
            ends[expected[2]] = ends.get(expected[2], 0) + 1
    assert ends[179] > 3000 and ends[0] > 3000


def test_the_reference_picks_brdfreads_bins_off_the_plane():
    rng = np.random.default_rng(7)
    for _ in range(3000):
        ti, to = rng.uniform(0.01, math.pi / 2 - 0.01, 2)
        fi, fo = rng.uniform(-math.pi, math.pi, 2)
        assert ours(direction(ti, fi), direction(to, fo)) == brdfread_bins(ti, fi, to, fo)


@pytest.fixture(scope="module")
def ramp(tmp_path_factory):
    """A table whose entry names its bins: red θ_d, green θ_h, blue φ_d (bin + 1)/180."""
    ih, idd, ip = np.meshgrid(np.arange(90), np.arange(90), np.arange(180), indexing="ij")
    table = np.stack([(idd + 1) / 90, (ih + 1) / 90, (ip + 1) / 180], axis=-1) * 0.2
    path = tmp_path_factory.mktemp("brdf") / "ramp.binary"
    merl.write(path, table)
    return path, merl.read(path)


def test_the_lobe_looks_up_brdfreads_bins(ramp):
    """lobe's viewer at θo < 0 is on the light's side: f = the port's entry (R = π·f·cos θi)."""
    path, table = ramp
    incident = 20.3
    theta_out = -np.arange(0.6, 89, 1.7)
    R = lobe({"model": "measured", "file": str(path)}, incident, theta_out)
    ti = math.radians(incident)
    for r, to in zip(R, np.radians(-theta_out)):
        if on_a_boundary(direction(ti), direction(to)):
            continue
        f = table[brdfread_bins(ti, 0.0, to, 0.0)]
        np.testing.assert_allclose(r, math.pi * f * math.cos(ti), rtol=1e-12)
    assert (R[:, 2] > 0.19 * math.pi * math.cos(ti)).any()  # bin 179 (φ_d = π) is among them


@pytest.mark.parametrize("alpha,beta,phi_bin", [(40.3, -10.1, 179), (40.3, 4.6, 0), (25.7, -8.2, 179)])
def test_the_glsl_picks_brdfreads_bins_at_phi_d_pi(ramp, alpha, beta, phi_bin):
    """A plane seen by a parallel camera turned α about y, an infinite viewer (v = view axis)
    and a camera-frame light at β in the same plane: every vector's y is exactly 0, so φ_d is
    exactly 0 or π. In view space n = (−sin α, 0, cos α), v = z, l = (sin β, 0, cos β). The
    pixel (display: no encoding) is π·f·(n·l) of the port's bins. Measured: 0–1 levels."""
    path, table = ramp
    a, b = math.radians(alpha), math.radians(beta)
    spec = {
        "render": {"size": [48, 48], "background": "black", "color_space": "display"},
        "camera": {"position": [5 * math.sin(a), 0, 5 * math.cos(a)], "focal_point": [0, 0, 0], "view_up": [0, 1, 0],
                   "projection": "parallel", "parallel_scale": 0.5, "viewer": "infinite"},
        "lights": [{"type": "directional", "direction": [-math.sin(b), 0, -math.cos(b)], "frame": "camera"}],
        "objects": [{"source": {"primitive": "plane", "size": 4, "resolution": 1},
                     "material": {"model": "measured", "file": str(path)}}],
    }
    img = pipeline.load(spec).render().astype(int)
    theta_in, theta_out = abs(b + a), abs(a)  # l and v both on the +x side of n's frame
    bins = brdfread_bins(theta_in, 0.0, theta_out, 0.0)
    assert bins[2] == phi_bin
    expected = np.round(255 * np.clip(math.pi * table[bins] * math.cos(theta_in), 0, 1))
    assert np.abs(img[8:40, 8:40] - expected).max() <= 1
