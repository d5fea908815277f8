"""Normal and bump maps (docs/README.md#textures) against normals written out here: a constant tangent-space
normal map is the analytically tilted normal, a height ramp ``h = k·u`` the tilted plane."""
from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv
from PIL import Image

import pipeline
from pipeline.reference import render_reference
from tests.conftest import interior, material_error

LIGHT = np.array([-0.4, -0.3, -1.0])  # the way the light travels: n·l varies with a tilt in x or y
TEXEL = np.array([60, 200, 220])  # a constant tangent-space normal, (n + 1)/2 in 8 bits


def _encode(c):
    c = np.clip(c, 0, 1)
    return np.where(c <= 0.0031308, 12.92 * c, 1.055 * c ** (1 / 2.4) - 0.055) * 255


def lit_plane(tmp_path, material: dict, transform=None, filters=None, size=(24, 24)) -> np.ndarray:
    obj = {"source": {"primitive": "plane", "size": 1.0, "resolution": 2}, "material": {"model": "lambert", "ambient": 0.0, "color": "white", **material}}
    if transform:
        obj["transform"] = transform
    if filters:
        obj["filters"] = filters
    scene = pipeline.load({
        "render": {"size": list(size), "background": "black"},
        "camera": {"position": [0, 0, 5], "focal_point": [0, 0, 0], "view_up": [0, 1, 0], "projection": "parallel",
                   "parallel_scale": 1.0},
        "lights": [{"type": "directional", "direction": LIGHT.tolist()}],
        "objects": [obj],
    })
    return scene.render(), scene


def expected_level(n: np.ndarray) -> float:
    """lambert, k_d = C_d = E = 1: max(n·l, 0), encoded."""
    return float(_encode(max(np.dot(n / np.linalg.norm(n), -LIGHT / np.linalg.norm(LIGHT)), 0.0)))


def _write_normal_map(tmp_path) -> str:
    Image.fromarray(np.tile(TEXEL.astype(np.uint8), (2, 2, 1))).save(tmp_path / "n.png")
    return str(tmp_path / "n.png")


def _centre(image: np.ndarray) -> np.ndarray:
    return image[8:16, 8:16, 0].astype(float)  # well inside the plane (half the view)


def test_a_constant_normal_map_is_the_analytically_tilted_normal(tmp_path):
    m = TEXEL / 255 * 2 - 1  # tangent space: x along +u (+x), y along +v (+y), z along n (+z)
    image, _ = lit_plane(tmp_path, {"normal_map": {"file": _write_normal_map(tmp_path)}})
    # measured: 0 levels off (float32 against float64); within a level. Deliberate
    # mistakes (their values computed the same way): y flipped (DirectX convention) is 53 levels
    # off, sRGB-decoding the texels 111
    assert np.abs(_centre(image) - expected_level(m)).max() <= 1
    flat, _ = lit_plane(tmp_path, {})
    assert abs(_centre(flat).mean() - expected_level(np.array([0, 0, 1.0]))) <= 1
    assert abs(_centre(image).mean() - _centre(flat).mean()) > 10  # the tilt shows


def test_strength_scales_the_tangent_part(tmp_path):
    m = TEXEL / 255 * 2 - 1
    image, _ = lit_plane(tmp_path, {"normal_map": {"file": _write_normal_map(tmp_path), "strength": 0.5}})
    assert np.abs(_centre(image) - expected_level(m * [0.5, 0.5, 1])).max() <= 1


def test_normal_maps_follow_a_non_uniform_scale_and_rotation(tmp_path):
    """The frame comes from the transformed surface: t along M·x̂ (here R·x̂ after a 3x scale in
    x), n along M⁻ᵀ·ẑ. (On a plane whose u runs along a scale axis the two rules for t agree;
    what this checks is that the frame turns with the object.)"""
    angle = np.radians(30)
    rot = np.array([[np.cos(angle), -np.sin(angle), 0], [np.sin(angle), np.cos(angle), 0], [0, 0, 1]])
    m = TEXEL / 255 * 2 - 1
    image, _ = lit_plane(tmp_path, {"normal_map": {"file": _write_normal_map(tmp_path)}},
                         transform={"scale": [3, 1, 1], "rotate": [0, 0, 30]})
    # measured: 0 levels; the frame left unrotated (t = x̂) would be 27 levels off
    assert np.abs(_centre(image) - expected_level(rot @ m)).max() <= 1


HEAD_ON = np.array([0.0, 0.0, -1.0])  # along the view: every rule below gives a lit, distinct level


def _frame_level(dpdu, dpdv, n, m) -> float:
    """The lit level (lambert, light :data:`HEAD_ON`) of tangent-space normal ``m`` in the frame
    built from ``dpdu``, ``dpdv`` and ``n`` as docs/README.md#textures builds it: t = dpdu orthogonalised
    against n, b = w·(n × t)."""
    n = n / np.linalg.norm(n)
    t = dpdu - n * np.dot(n, dpdu)
    t /= np.linalg.norm(t)
    w = np.sign(np.dot(np.cross(dpdu, dpdv), n))
    perturbed = m[0] * t + m[1] * w * np.cross(n, t) + m[2] * n
    return float(_encode(max(np.dot(perturbed / np.linalg.norm(perturbed), -HEAD_ON), 0.0)))


def test_normal_maps_on_a_tilted_plane_take_tangents_by_m_and_normals_by_m_inverse_transpose(tmp_path):
    """A plane given as a mesh, tilted and with u running along no axis, then scaled non-uniformly:
    ∂p/∂u = S·A and n ∝ S⁻¹·(A × B) (the transformed surface's own), which the wrong rules
    (tangents by S⁻ᵀ, normals by S) miss by many levels. (The axis-aligned plane above cannot
    tell them apart: there u runs along a scale axis.)"""
    a, b = np.array([0.8, 0.3, 0.35]), np.array([-0.25, 0.9, 0.3])  # ∂p/∂u, ∂p/∂v in the object's frame
    plane = pv.Plane(i_size=1, j_size=1, i_resolution=2, j_resolution=2)  # u along +x, v along +y
    xy = np.asarray(plane.points)[:, :2]
    plane.points = xy[:, :1] * a + xy[:, 1:] * b
    plane.point_data.remove("Normals")
    plane.save(tmp_path / "tilted.vtp")
    scale = np.array([1.5, 1.0, 3.0])
    scene = pipeline.load({
        "render": {"size": [24, 24], "background": "black"},
        "camera": {"position": [0, 0, 5], "focal_point": [0, 0, 0], "view_up": [0, 1, 0], "projection": "parallel",
                   "parallel_scale": 1.0},
        "lights": [{"type": "directional", "direction": HEAD_ON.tolist()}],
        "objects": [{"source": {"file": str(tmp_path / "tilted.vtp")}, "transform": {"scale": scale.tolist()},
                     "material": {"model": "lambert", "ambient": 0.0, "color": "white",
                                  "normal_map": {"file": _write_normal_map(tmp_path)}}}],
    })
    image = _centre(scene.render())
    m = TEXEL / 255 * 2 - 1
    right = _frame_level(scale * a, scale * b, np.cross(a, b) / scale, m)
    # measured: 0 levels off (157 against 157.3), the reference too. The wrong rules, computed
    # the same way: tangents by S⁻ᵀ (= S⁻¹) is 13 levels off, normals by S 51, both 47; the
    # plane without its normal map 45
    assert np.abs(image - right).max() <= 1
    for wrong in (_frame_level(a / scale, b / scale, np.cross(a, b) / scale, m),
                  _frame_level(scale * a, scale * b, np.cross(a, b) * scale, m),
                  _frame_level(a / scale, b / scale, np.cross(a, b) * scale, m)):
        assert abs(image.mean() - wrong) > 5
    assert np.abs(render_reference(scene).pixels[8:16, 8:16, 0] - right).max() <= 1


def test_mirrored_texture_coordinates_keep_the_handedness(tmp_path):
    """u growing along −x: the map's x points along −x, its y still along +v (+y)."""
    m = TEXEL / 255 * 2 - 1
    mirror = [{"texture_map": {"plane": {"origin": [0.5, -0.5, 0], "point_u": [-0.5, -0.5, 0], "point_v": [0.5, 0.5, 0]}}}]
    image, _ = lit_plane(tmp_path, {"normal_map": {"file": _write_normal_map(tmp_path)}}, filters=mirror)
    # measured: 0 levels; without the handedness (b = n × t always) y flips: 37 levels off
    assert np.abs(_centre(image) - expected_level(m * [-1, 1, 1])).max() <= 1


def test_a_height_ramp_bumps_the_plane_into_the_tilted_plane(tmp_path):
    ramp = np.tile(np.arange(256, dtype=np.uint8), (4, 1))  # texel i = i/255 at u = (i + ½)/256
    Image.fromarray(np.repeat(ramp[..., None], 3, axis=2)).save(tmp_path / "h.png")
    k = 0.3  # scale: h = k·texel, so dh/du = k·256/255 on a unit plane
    image, scene = lit_plane(tmp_path, {"bump": {"file": str(tmp_path / "h.png"), "scale": k}})
    tilted = np.array([-k * 256 / 255, 0.0, 1.0])  # the plane z = h(x + ½): normal (−dh/dx, 0, 1)
    # measured: 0 levels off; the derivative's sign flipped (a deliberate mistake) is 25 off
    assert np.abs(_centre(image) - expected_level(tilted)).max() <= 1
    ref = render_reference(scene)
    assert np.abs(ref.pixels[8:16, 8:16, 0].astype(float) - expected_level(tilted)).max() <= 1


def test_noise_bumps_a_sphere_as_the_reference_does():
    scene = pipeline.load({
        "render": {"size": [64, 64], "background": "black"},
        "lights": [{"type": "directional", "direction": [-1, -1, -1]}],
        "objects": [{"source": {"primitive": "sphere", "resolution": 64},
                     "filters": [{"texture_map": {"sphere": {"center": [0, 0, 0]}}}],
                     "material": {"model": "phong", "bump": {"noise": {"frequency": 8, "seed": 1}, "scale": 0.02}}}],
    })
    gpu, ref = scene.render(), render_reference(scene)
    smooth = pipeline.load({
        "render": {"size": [64, 64], "background": "black"},
        "lights": [{"type": "directional", "direction": [-1, -1, -1]}],
        "objects": [{"source": {"primitive": "sphere", "resolution": 64}, "material": {"model": "phong"}}]}).render()
    hit = ref.object_index >= 0
    off = np.abs(gpu.astype(int) - ref.pixels.astype(int)).max(axis=-1)[hit]
    bumps = np.abs(gpu.astype(int) - smooth.astype(int)).max(axis=-1)[hit]
    ref_bumps = np.abs(ref.pixels.astype(int) - smooth.astype(int)).max(axis=-1)[hit]
    # measured: GPU against reference 0.0 levels mean and p99 (the G-buffer's float32 uv and
    # frames are the GPU's own); the bumps change pixels by 8.4 levels on average
    assert off.mean() < 0.5 and bumps.mean() > 4 and ref_bumps.mean() > 4


def test_normal_and_bump_map_errors_are_located(tmp_path):
    mesh = pv.Plane().triangulate()
    mesh.active_texture_coordinates = np.zeros((mesh.n_points, 2), dtype=np.float32)  # every face degenerate in uv
    mesh.save(tmp_path / "flat_uv.vtp")
    _write_normal_map(tmp_path)

    err = material_error(tmp_path, "{model: lambert, normal_map: {file: n.png}}", "{file: flat_uv.vtp}", cli=True)
    assert "objects[0].material.normal_map" in err and "degenerate" in err and "texture_map" in err
    err = material_error(tmp_path, "{model: lambert, bump: {file: n.png}}", object_keys="    interpolation: gouraud\n")
    assert "objects[0].material.bump" in err and "interpolation: phong" in err
    assert "unlit reads no normals" in material_error(tmp_path, "{model: unlit, normal_map: {file: n.png}}")
    assert "not both" in material_error(tmp_path, "{model: lambert, normal_map: {file: n.png}, bump: {file: n.png}}")
    assert "objects[0].material.normal_map.file" in material_error(tmp_path, "{model: lambert, normal_map: {file: none.png}}")


def _two_quads(shared: bool) -> pv.PolyData:
    """Two unit quads side by side in z = 0 (x in [−1, 0] and [0, 1]), two triangles each. The left
    has u = x + 1, v = y + ½; the right's texture coordinates have no area: with ``shared`` it
    shares the middle edge's points (and their coordinates) and its outer points repeat them,
    else its four points are its own and all at (0.3, 0.3)."""
    left = [[-1, -0.5, 0], [0, -0.5, 0], [0, 0.5, 0], [-1, 0.5, 0]]
    right = [[0, -0.5, 0], [1, -0.5, 0], [1, 0.5, 0], [0, 0.5, 0]]
    uv = [[0, 0], [1, 0], [1, 1], [0, 1]]
    if shared:
        points, faces = left + right[1:3], [0, 1, 2, 0, 2, 3, 1, 4, 5, 1, 5, 2]
        uv = uv + [[1, 0], [1, 1]]
    else:
        points, faces = left + right, [0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7]
        uv = uv + [[0.3, 0.3]] * 4
    mesh = pv.PolyData(np.array(points, dtype=float), np.hstack([[3, *faces[i:i + 3]] for i in range(0, 12, 3)]))
    mesh.active_texture_coordinates = np.array(uv, dtype=np.float32)
    return mesh


@pytest.mark.parametrize("shared", [False, True])
def test_faces_with_degenerate_texture_coordinates_among_good_ones(tmp_path, shared):
    """The fallback (docs/README.md): a vertex takes the frame of its faces whose coordinates have
    area; one with none keeps its unperturbed normal. So a separate degenerate quad is lit as the
    plain plane, and one sharing an edge with a good quad takes that quad's frame; no NaN, and the
    good quad (and all of it) as the reference."""
    _two_quads(shared).save(tmp_path / "two.vtp")
    scene = pipeline.load({
        "render": {"size": [48, 24], "background": "black"},
        "camera": {"position": [0, 0, 5], "focal_point": [0, 0, 0], "view_up": [0, 1, 0], "projection": "parallel",
                   "parallel_scale": 0.5},
        "lights": [{"type": "directional", "direction": LIGHT.tolist()}],
        "objects": [{"source": {"file": str(tmp_path / "two.vtp")},
                     "material": {"model": "lambert", "ambient": 0.0, "color": "white", "normal_map": {"file": _write_normal_map(tmp_path)}}}],
    })
    gpu, ref = scene.render()[..., 0].astype(float), render_reference(scene)
    assert np.isfinite(ref.shaded[ref.object_index >= 0]).all()
    m = TEXEL / 255 * 2 - 1
    left, right = gpu[4:20, 3:21], gpu[4:20, 27:45]  # inner pixels of each quad
    assert np.abs(left - expected_level(m)).max() <= 1
    # measured: 0 levels off on both quads and against the reference everywhere
    if shared:
        assert np.abs(right - expected_level(m)).max() <= 1
    else:
        assert np.abs(right - expected_level(np.array([0.0, 0.0, 1.0]))).max() <= 1
    assert np.abs(gpu - ref.pixels[..., 0]).max() <= 1


def test_a_bumped_anisotropic_sphere_builds_its_frame_on_the_bumped_normal_as_the_reference_does():
    """Ward's frame is built after the surface stage, on the bumped normal, on the GPU and in
    the reference alike (a frame on the smooth normal moves the highlight)."""
    scene = pipeline.load({
        "render": {"size": [64, 64], "background": "black"},
        "lights": [{"type": "directional", "direction": [-1, -1, -1]}],
        "objects": [{"source": {"primitive": "sphere", "resolution": 64},
                     "filters": [{"texture_map": {"sphere": {"center": [0, 0, 0]}}}],
                     "material": {"model": "anisotropic", "specular": 0.9, "roughness": [0.05, 0.4], "tangent": [0, 1, 0],
                                  "bump": {"noise": {"frequency": 6, "seed": 2}, "scale": 0.04}}}],
    })
    gpu, ref = scene.render(), render_reference(scene)
    hit = ref.object_index >= 0
    off = np.abs(gpu.astype(int) - ref.pixels.astype(int)).max(axis=-1)[hit]
    assert np.percentile(off, 99) <= 2 and off.mean() < 0.3


@pytest.mark.parametrize("source", ["primitive", "coarse file"])
def test_a_normal_mapped_sphere_at_half_strength_matches_the_reference(tmp_path, source):
    """``strength`` scales only the map's x and y, and on a coarse mesh the faces' ∂p/∂u is not
    perpendicular to the interpolated n (the frame orthogonalises it): the GPU and the
    reference agree per pixel, on the exact sphere and on a mesh file's."""
    rng = np.random.default_rng(5)
    m = rng.normal(0, 0.35, (16, 16, 3))
    m[..., 2] = 1.0
    m /= np.linalg.norm(m, axis=2, keepdims=True)
    Image.fromarray(np.rint((m + 1) / 2 * 255).astype(np.uint8)).save(tmp_path / "bumpy.png")
    mesh_source = {"primitive": "sphere", "resolution": 64}
    if source == "coarse file":
        pv.Sphere(theta_resolution=10, phi_resolution=8).save(tmp_path / "coarse.vtp")
        mesh_source = {"file": str(tmp_path / "coarse.vtp")}
    scene = pipeline.load({
        "render": {"size": [64, 64], "background": "black"},
        "lights": [{"type": "directional", "direction": [-1, -1, -1]}],
        "objects": [{"source": mesh_source,
                     "filters": [{"texture_map": {"sphere": {"center": [0, 0, 0]}}}],
                     "material": {"model": "phong", "specular": 0.6,
                                  "normal_map": {"file": str(tmp_path / "bumpy.png"), "strength": 0.5}}}],
    })
    gpu, ref = scene.render(), render_reference(scene)
    hit = interior(ref.object_index >= 0)
    off = np.abs(gpu.astype(int) - ref.pixels.astype(int)).max(axis=-1)[hit]
    assert np.percentile(off, 99) <= 2 and off.mean() < 0.3, (off.mean(), np.percentile(off, 99))


def test_a_bumped_plane_stretched_by_its_transform_matches_the_reference():
    """scale [2, 1, 1]: ∂p/∂u doubles in length (a tangent moves by the matrix itself, not by the
    inverse transpose as normals do), so the bumps' slopes along u halve, on the GPU and in the
    reference's exact plane alike."""
    scene = pipeline.load({
        "render": {"size": [64, 64], "background": "black"},
        "camera": {"position": [0.3, -1.2, 3.0], "focal_point": [0, 0, 0]},
        "lights": [{"type": "directional", "direction": [-1, -0.5, -1]}],
        "objects": [{"source": {"primitive": "plane", "size": 1.5, "resolution": 16}, "transform": {"scale": [2, 1, 1]},
                     "material": {"model": "lambert", "bump": {"noise": {"frequency": 6, "seed": 4}, "scale": 0.05}}}],
    })
    gpu, ref = scene.render(), render_reference(scene)
    hit = interior(ref.object_index >= 0)
    off = np.abs(gpu.astype(int) - ref.pixels.astype(int)).max(axis=-1)[hit]
    assert hit.sum() > 1000 and np.percentile(off, 99) <= 2 and off.mean() < 0.3, (off.mean(), np.percentile(off, 99))
