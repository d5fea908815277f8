"""Textures as C_d (docs/README.md#textures), against values computed here: the analytic checker seen through a
pinhole camera (ray–plane, uv, square parity), texels decoded and multiplied by hand, the
bilinear ramp and the mip level's mean written out; and screen-space distortion."""
from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv
from PIL import Image
from scipy import ndimage

import filters
import pipeline
from pipeline.detail.texels import STRIP_ROWS, mip_levels
from pipeline.reference import render_reference
from tests.conftest import material_error, run_cli

W, H = 160, 120
CAMERA = {"position": [0.0, -1.6, 0.9], "focal_point": [0.0, 0.1, 0.0], "view_up": [0.0, 0.0, 1.0], "view_angle": 60}
SQUARES = (8, 4)  # unequal, so that swapping u and v shows
DARK, LIGHT = 0.2, 0.9  # sRGB-encoded greys: decoding them matters


def checker_scene(interpolation="phong", space="perspective", filter_="nearest", resolution=1, model="lambert") -> dict:
    material = {"model": model, "texture": {"checker": {"squares": list(SQUARES), "colors": [[DARK] * 3, [LIGHT] * 3]},
                                            "filter": filter_}}
    if model == "lambert":
        material["ambient"] = 0.0
    return {
        "render": {"size": [W, H], "background": "black"},
        "camera": CAMERA,
        "lights": [{"type": "directional", "direction": [0, 0, -1]}],  # n·l = 1 on the plane: R = C_d
        "objects": [{"source": {"primitive": "plane", "size": 2.0, "resolution": resolution},
                     "interpolation": interpolation, "interpolation_space": space, "material": material}],
    }


def _camera_frame() -> tuple[np.ndarray, ...]:
    """CAMERA's eye, its unit forward, right and up vectors, and tan(half the view angle)."""
    eye, target, up = (np.asarray(CAMERA[k], dtype=np.float64) for k in ("position", "focal_point", "view_up"))
    forward = (target - eye) / np.linalg.norm(target - eye)
    right = np.cross(forward, up)
    right /= np.linalg.norm(right)
    true_up = np.cross(right, forward)
    half = np.tan(np.radians(CAMERA["view_angle"]) / 2)
    return eye, forward, right, true_up, half


def pinhole_uv() -> np.ndarray:
    """(H, W, 2) uv where the ray through each pixel centre meets the plane z = 0 (u = x/2 + ½,
    v = y/2 + ½ on the size-2 plane); NaN off the plane. Written from the camera's definition."""
    eye, forward, right, true_up, half = _camera_frame()
    x = (np.arange(W) + 0.5) / W * 2 - 1
    y = 1 - (np.arange(H) + 0.5) / H * 2
    d = forward + half * (W / H) * x[None, :, None] * right + half * y[:, None, None] * true_up
    t = -eye[2] / d[..., 2]
    p = eye + t[..., None] * d
    uv = p[..., :2] / 2 + 0.5
    on = (t > 0) & (np.abs(p[..., 0]) <= 1) & (np.abs(p[..., 1]) <= 1)
    return np.where(on[..., None], uv, np.nan)


def parity(uv: np.ndarray) -> np.ndarray:
    """Square (⌊u·nu⌋, ⌊v·nv⌋)'s colour index (i + j) mod 2; -1 off the plane."""
    inside = np.isfinite(uv).all(axis=-1)
    ij = np.floor(np.nan_to_num(uv) * SQUARES).astype(int)
    return np.where(inside, (ij[..., 0] + ij[..., 1]) % 2, -1)


def away_from_edges(p: np.ndarray) -> np.ndarray:
    """Pixels whose 3 × 3 neighbourhood is all one square (edges and silhouettes excluded)."""
    same = (ndimage.maximum_filter(p, 3) == p) & (ndimage.minimum_filter(p, 3) == p)
    return same & (p >= 0)


def seen_parity(image: np.ndarray) -> np.ndarray:
    """Which checker colour each pixel is nearer to (its 8-bit grey)."""
    grey = image[..., 1].astype(float)
    return (np.abs(grey - LIGHT * 255) < np.abs(grey - DARK * 255)).astype(int)


def wrong_squares(image: np.ndarray) -> float:
    expected = parity(pinhole_uv())
    keep = away_from_edges(expected)
    return float((seen_parity(image)[keep] != expected[keep]).mean())


@pytest.mark.parametrize("interpolation", ["phong", "gouraud", "flat"])
def test_a_checker_plane_in_perspective_shows_the_analytic_squares(interpolation):
    image = pipeline.load(checker_scene(interpolation)).render()
    # measured: 0.0 wrong away from edges for all three (nearest texel, 64 texels a square, so a
    # square's colour is exact there); the bound is 0.5 %. Deliberate mistakes that fail it:
    # uv swapped in the shader (sp_surface_inputs(s, sp_uv.yx)): 54 %; interpolation_space screen: 39 %.
    assert wrong_squares(image) < 0.005
    # the squares' colours are the decoded texels shaded (R = C_d) and encoded again: the file's greys
    keep = away_from_edges(parity(pinhole_uv()))
    levels = np.unique(image[keep][:, 1])
    assert set(levels) <= {round(DARK * 255), round(LIGHT * 255)}


def test_screen_space_interpolation_on_two_triangles_distorts_the_checker():
    """Halfway in screen space is not halfway in world space: uv interpolated without
    perspective division across the plane's two triangles puts squares where they are not."""
    perspective = pipeline.load(checker_scene()).render()
    screen = pipeline.load(checker_scene(space="screen")).render()
    # measured: 39 % of the pixels away from square edges show the wrong square in screen space
    # (0 % perspective), 21 % of all pixels differ; deliberate mistake: screen's varyings left
    # smooth (perspective-correct) gives 0 % and fails
    assert wrong_squares(screen) > 0.10
    assert np.mean(np.any(screen != perspective, axis=-1)) > 0.10
    # finely tessellated (16 x 16 squares of two triangles), the error goes with each triangle's
    # depth range: measured 0 %
    fine = pipeline.load(checker_scene(space="screen", resolution=16)).render()
    assert wrong_squares(fine) < 0.005


def test_screen_space_uv_is_affine_in_the_pixel_within_each_triangle():
    """The screen-space image is the checker at uv interpolated linearly in pixel coordinates
    between the projected corners (computed here), not a distorted picture of another kind."""
    screen = pipeline.load(checker_scene(space="screen")).render()
    corners = np.array([[-1, -1, 0], [1, -1, 0], [-1, 1, 0], [1, 1, 0]], dtype=np.float64)  # pv.Plane's, uv = (x+1)/2
    triangles = [(0, 1, 2), (1, 3, 2)]  # pv.Plane(1 x 1).triangulate()
    px = _project(corners)
    yy, xx = np.mgrid[0:H, 0:W] + 0.5
    uv = np.full((H, W, 2), np.nan)
    for tri in triangles:
        a, b, c = px[list(tri)]
        m = np.array([[b[0] - a[0], c[0] - a[0]], [b[1] - a[1], c[1] - a[1]]])
        s, t = np.linalg.solve(m, np.stack([xx - a[0], yy - a[1]]).reshape(2, -1)).reshape(2, H, W)
        inside = (s >= 0) & (t >= 0) & (s + t <= 1)
        tuv = (corners[list(tri), :2] + 1) / 2
        uv[inside] = (tuv[0] + s[..., None] * (tuv[1] - tuv[0]) + t[..., None] * (tuv[2] - tuv[0]))[inside]
    expected = parity(uv)
    keep = away_from_edges(expected)
    # measured: 0.0 %; perspective-correct uv (a deliberate mistake here) gives 25 %
    assert float((seen_parity(screen)[keep] != expected[keep]).mean()) < 0.005


def _project(points: np.ndarray) -> np.ndarray:
    """Pixel coordinates (x right, y down, pixel centres at +½) of world points through CAMERA."""
    eye, forward, right, true_up, half = _camera_frame()
    rel = points - eye
    depth = rel @ forward
    x = (rel @ right) / depth / (half * W / H)
    y = (rel @ true_up) / depth / half
    return np.stack([(x + 1) / 2 * W, (1 - y) / 2 * H], axis=1)


def test_the_reference_makes_the_same_lookups():
    """The float64 reference against the GPU, per filter: the same texels at the same uv."""
    for filter_ in ("nearest", "linear", "mipmap"):
        scene = pipeline.load(checker_scene(filter_=filter_))
        gpu, ref = scene.render(), render_reference(scene)
        hit = ref.object_index >= 0
        off = np.abs(gpu.astype(int) - ref.pixels.astype(int)).max(axis=-1)[hit]
        # measured: 2 pixels of 9750 (0.02 %) more than 2 levels off, on square edges where
        # float32 and float64 uv round to different texels; the mean 0.03-0.04 levels. Bounds
        # 10x and 5x
        assert (off > 2).mean() < 0.002, filter_
        assert off.mean() < 0.2, filter_


def _flat_view(texture: dict, model: dict, size=(32, 32), color_space="linear") -> np.ndarray:
    """The unit plane filling a parallel view (its width), ``size`` pixels."""
    return pipeline.load({
        "render": {"size": list(size), "background": "black", "color_space": color_space},
        "camera": {"position": [0, 0, 5], "focal_point": [0, 0, 0], "view_up": [0, 1, 0], "projection": "parallel",
                   "parallel_scale": 0.5 * size[1] / size[0]},
        "objects": [{"source": {"primitive": "plane", "size": 1.0, "resolution": 1}, "material": {**model, "texture": texture}}],
    }).render()


def _srgb_decode(c):
    c = np.asarray(c, dtype=np.float64)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def _srgb_encode(c):
    c = np.clip(np.asarray(c, dtype=np.float64), 0, 1)
    return np.where(c <= 0.0031308, 12.92 * c, 1.055 * c ** (1 / 2.4) - 0.055)


@pytest.mark.parametrize("color_space", ["linear", "display"])
def test_a_file_texture_is_decoded_and_multiplied_by_the_colour(tmp_path, color_space):
    texels = np.random.default_rng(3).integers(0, 256, (4, 4, 3), dtype=np.uint8)
    Image.fromarray(texels).save(tmp_path / "t.png")
    color = [1.0, 0.5, 0.25]
    image = _flat_view({"file": str(tmp_path / "t.png"), "filter": "nearest"}, {"model": "unlit", "color": color},
                       color_space=color_space)
    texel_rows = texels[np.arange(32) // 8][:, np.arange(32) // 8]  # 8 pixels a texel; the file's row 0 is the top
    if color_space == "linear":
        expected = _srgb_encode(_srgb_decode(texel_rows / 255.0) * _srgb_decode(color)) * 255
    else:  # display: shading on encoded values, no conversion
        expected = texel_rows / 255.0 * np.asarray(color) * 255
    # measured: at most 0 levels off for linear, 0 for display (float32 against float64, same rounding)
    assert np.abs(image.astype(float) - np.rint(expected)).max() <= 1


def test_the_linear_filter_is_a_ramp_between_texel_centres(tmp_path):
    Image.fromarray(np.array([[[0, 0, 0], [255, 255, 255]]], dtype=np.uint8)).save(tmp_path / "ramp.png")
    image = _flat_view({"file": str(tmp_path / "ramp.png"), "filter": "linear", "wrap": "clamp"}, {"model": "unlit"},
                       size=(40, 4))
    u = (np.arange(40) + 0.5) / 40
    expected = _srgb_encode(np.clip(2 * u - 0.5, 0, 1)) * 255  # centres at u = ¼ (black) and ¾ (white), linear light
    # measured: 0.5 levels at most (float32 weights); a deliberate mistake, interpolating the
    # encoded texels, is off by up to 60
    assert np.abs(image[2, :, 0] - expected).max() <= 1


def test_mipmap_averages_what_a_pixel_covers(tmp_path):
    one_texel_checker = ((np.indices((64, 64)).sum(axis=0) % 2) * 255).astype(np.uint8)
    Image.fromarray(np.repeat(one_texel_checker[..., None], 3, axis=2)).save(tmp_path / "fine.png")
    texture = {"file": str(tmp_path / "fine.png")}
    mip = _flat_view({**texture, "filter": "mipmap"}, {"model": "unlit"}, size=(20, 20))
    near = _flat_view({**texture, "filter": "nearest"}, {"model": "unlit"}, size=(20, 20))
    # 3.2 texels a pixel: λ = 1.68, and every level from 1 on is the mean, 0.5 in linear light = 188
    assert np.abs(mip.astype(int) - 188).max() <= 1
    assert np.isin(near, (0, 255)).all()  # nearest aliases: each pixel one texel, black or white


def test_texture_map_plane_gives_the_projection_asked_for():
    import pyvista as pv

    import filters

    mesh = pv.Sphere(radius=1.0)
    out = filters.texture_map(mesh, plane={"origin": (-1, -1, 0), "point_u": (1, -1, 0), "point_v": (-1, 3, 0)})
    p = np.asarray(out.points)
    expected = np.stack([(p[:, 0] + 1) / 2, (p[:, 1] + 1) / 4], axis=1)
    assert np.abs(np.asarray(out.active_texture_coordinates) - expected).max() < 1e-6
    assert "Texture Coordinates" not in mesh.point_data  # the input is left alone
    with pytest.raises(ValueError, match="exactly one"):
        filters.texture_map(mesh)


def test_a_texture_map_step_textures_a_sphere_like_the_reference():
    scene = pipeline.load({
        "render": {"size": [64, 64], "background": "black"},
        "lights": [{"type": "directional", "direction": [-1, -1, -1]}],
        "objects": [{"source": {"primitive": "sphere", "resolution": 48},
                     "filters": [{"texture_map": {"sphere": {"center": [0, 0, 0]}}}],
                     "material": {"model": "phong", "texture": {"checker": {"squares": [8, 4], "colors": ["tan", "navy"]},
                                                                "filter": "nearest"}}}],
    })
    gpu, ref = scene.render(), render_reference(scene)
    assert ref.methods == ["gbuffer"]
    hit = ref.object_index >= 0
    off = np.abs(gpu.astype(int) - ref.pixels.astype(int)).max(axis=-1)[hit]
    # measured: 1.4 % of pixels more than 2 levels off (square edges: the G-buffer's float32 uv)
    assert (off > 2).mean() < 0.04


def test_bad_textures_are_located_errors(tmp_path):
    err = material_error(tmp_path, "{model: lambert, texture: {file: missing.png}}", cli=True)
    assert "s.yaml:4 objects[0].material.texture.file" in err and "missing.png" in err and "not found" in err
    (tmp_path / "junk.png").write_bytes(b"GIF89a not a png")
    assert "not a PNG or JPEG" in material_error(tmp_path, "{model: lambert, texture: {file: junk.png}}")
    huge = bytearray(b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR" + (100000).to_bytes(4, "big") * 2 + b"\x08\x02\x00\x00\x00")
    (tmp_path / "huge.png").write_bytes(bytes(huge) + b"\0" * 8 + b"IEND\xaeB`\x82")
    assert "claims 100000 x 100000 texels" in material_error(tmp_path, "{model: lambert, texture: {file: huge.png}}")
    tall = bytearray(huge)
    tall[16:20] = (4).to_bytes(4, "big")  # 4 texels wide, 100000 tall: each side is bounded
    (tmp_path / "tall.png").write_bytes(bytes(tall) + b"\0" * 8 + b"IEND\xaeB`\x82")
    assert "claims 4 x 100000 texels" in material_error(tmp_path, "{model: lambert, texture: {file: tall.png}}")
    err = material_error(tmp_path, "{model: lambert, texture: {checker: {}}}", "{primitive: sphere}")
    assert "objects[0].material.texture" in err and "texture coordinates, and this mesh has none" in err and "texture_map" in err
    err = material_error(tmp_path, "{model: gooch, texture: {checker: {}}}\n    interpolation: gouraud")
    assert "objects[0].material.texture" in err and "tone_space: linear" in err
    assert "unknown key 'texture'" in material_error(tmp_path, "{model: measured, tabulate: {model: lambert}, texture: {checker: {}}}")
    err = material_error(tmp_path, "{model: lambert, texture: {wrap: clamp}}")
    assert "one of the two" in err
    Image.fromarray(np.full((4, 4, 3), 90, np.uint8)).save(tmp_path / "grey.png")
    for both in ("{model: lambert, texture: {file: grey.png, checker: {}}}",  # which one? neither silently
                 "{model: lambert, bump: {file: grey.png, noise: {}}}"):
        err = material_error(tmp_path, both)
        assert "one of the two" in err and ("objects[0].material.texture" in err or "objects[0].material.bump" in err)


@pytest.mark.parametrize("model", ["lambert", "unlit"])
def test_screen_space_applies_to_mapped_data_colours(model):
    """A plane coloured by elevation along y, seen in perspective: per pixel, the colour's
    scalar is interpolated with (perspective) or without (screen) the depth division."""
    def render(space: str, resolution: int = 1) -> np.ndarray:
        cfg = checker_scene(space=space, resolution=resolution, model=model)
        cfg["objects"][0]["filters"] = [{"elevation": {"low": [0, -1, 0], "high": [0, 1, 0]}}]
        cfg["objects"][0]["material"] = {"model": model, "color": {"array": "elevation", "cmap": "gray"}}
        if model == "lambert":
            cfg["objects"][0]["material"]["ambient"] = 0.0
        return pipeline.load(cfg).render()

    perspective, screen = render("perspective"), render("screen")
    v = pinhole_uv()[..., 1]
    keep = away_from_edges(np.where(np.isfinite(v), 0, -1))
    grey = (np.array([perspective[..., 1], screen[..., 1]]) / 255.0)[:, keep]
    # perspective: the pixel's (encoded) grey is the elevation v where the ray meets the plane
    # (matplotlib's gray colormap holds encoded greys): measured within 0.0061 (half an entry and
    # 8-bit rounding); screen space: 0.26 off. Deliberate mistake: VTK's own (perspective)
    # colour-texture coordinates under screen space, as before, gives 0.0061 and fails
    assert np.abs(grey[0] - v[keep]).max() < 0.01
    assert np.abs(grey[1] - v[keep]).max() > 0.1
    # finely tessellated, the two agree again (measured: 0.0061)
    assert np.abs(render("screen", 16)[..., 1][keep] / 255.0 - v[keep]).max() < 0.01


def test_compare_measures_the_filters_and_screen_space_against_the_exact_texture():
    from pipeline.analysis.compare_textures import texture_trade
    from pipeline.config import load_config

    cfg = checker_scene(filter_="mipmap")
    cfg["render"]["size"] = [80, 60]
    cfg["objects"][0]["material"]["texture"]["checker"]["squares"] = [16, 16]  # minified at the far end
    errors = {(e.space, e.filter): e.mean for e in texture_trade(load_config(cfg)).errors}
    # measured (mean ΔE00): perspective nearest 9.1, linear 8.8, mipmap 3.1; screen 25-32. The
    # trade: screen space is far off whatever the filter, and mipmapping cuts the
    # minified checker's aliasing to a third
    assert all(errors[("screen", f)] > 2 * errors[("perspective", f)] for f in ("nearest", "linear", "mipmap"))
    assert errors[("perspective", "mipmap")] < 0.7 * errors[("perspective", "nearest")]


def test_no_output_replaces_a_texture_the_scene_reads(tmp_path):
    Image.fromarray(np.zeros((2, 2, 3), np.uint8)).save(tmp_path / "t.png")
    (tmp_path / "s.yaml").write_text("render: {size: [20, 20]}\nobjects:\n  - source: {primitive: plane}\n"
                                     "    material: {model: lambert, texture: {file: t.png}}\n")
    before = (tmp_path / "t.png").read_bytes()
    result = run_cli("render", tmp_path / "s.yaml", "-o", tmp_path / "t.png")
    assert result.returncode == 2 and "is an input file" in result.stderr
    assert (tmp_path / "t.png").read_bytes() == before


@pytest.mark.parametrize("wrap", ["repeat", "clamp"])
def test_wrap_outside_the_unit_square(tmp_path, wrap):
    texels = np.array([[[255, 0, 0], [0, 255, 0]], [[0, 0, 255], [255, 255, 255]]], dtype=np.uint8)  # top row first
    Image.fromarray(texels).save(tmp_path / "w.png")
    twice = [{"texture_map": {"plane": {"origin": [-0.5, -0.5, 0], "point_u": [0, -0.5, 0], "point_v": [-0.5, 0, 0]}}}]
    image = pipeline.load({
        "render": {"size": [16, 16], "background": "black"},
        "camera": {"position": [0, 0, 5], "focal_point": [0, 0, 0], "view_up": [0, 1, 0], "projection": "parallel",
                   "parallel_scale": 0.5},
        "objects": [{"source": {"primitive": "plane", "size": 1.0, "resolution": 1}, "filters": twice,
                     "material": {"model": "unlit", "texture": {"file": str(tmp_path / "w.png"), "filter": "nearest",
                                                                 "wrap": wrap}}}],
    }).render()
    uv = 2 * (np.arange(16) + 0.5) / 16  # 0..2 across the view, u along x, v along y (up)
    u, v = np.meshgrid(uv, uv[::-1])
    if wrap == "repeat":
        u, v = u % 1, v % 1
    i, j = np.minimum((u * 2).astype(int), 1), np.minimum((v * 2).astype(int), 1)
    expected = texels[::-1][j, i]  # row 0 of the table is v = 0, the file's bottom row
    assert np.array_equal(image, expected)


def test_a_mip_level_is_the_mean_of_its_blocks_even_with_an_odd_side():
    """5×3 texels: level 1 is 2×1, each texel the mean of the texels it covers (the odd last
    column joins the block before it, as a block of three), by hand; a constant image stays
    constant at every level."""
    image = np.arange(15, dtype=np.float64).reshape(3, 5, 1).repeat(3, axis=2)
    level1 = mip_levels(image)[0]
    rows = image.mean(axis=0)  # the three rows join one block (the odd last row with the block before it)
    expected = [rows[0:2].mean(axis=0), rows[2:5].mean(axis=0)]
    np.testing.assert_allclose(level1[0], expected, rtol=1e-7)  # held as float32
    assert all(np.allclose(level, 0.25) for level in mip_levels(np.full((7, 5, 3), 0.25)))
    # level 1 is made a strip of rows at a time: an odd last row past the strips joins the last block
    tall = np.arange(2 * STRIP_ROWS + 1, dtype=np.float64)[:, None, None].repeat(2, axis=1).repeat(3, axis=2)
    column = mip_levels(tall)[0][:, 0, 0]
    expected = np.append(np.arange(STRIP_ROWS - 1) * 2 + 0.5, (2 * STRIP_ROWS - 2 + 2 * STRIP_ROWS - 1 + 2 * STRIP_ROWS) / 3)
    np.testing.assert_allclose(column, expected, rtol=1e-7)


def test_texture_map_sphere_runs_u_from_0_to_1_and_back_with_no_seam():
    """u = acos((x − c_x)/ρ)/π, ρ the distance from the axis through the centre (by hand): the
    two halves mirror each other, so no seam squeezes the texture into one column."""
    mesh = pv.Sphere(theta_resolution=24, phi_resolution=12, center=(0.5, 0.0, 0.0))
    uv = np.asarray(filters.texture_map(mesh, sphere={"center": [0.5, 0, 0]}).active_texture_coordinates, np.float64)
    d = np.asarray(mesh.points, np.float64) - [0.5, 0, 0]
    rho = np.hypot(d[:, 0], d[:, 1])
    off_axis = rho > 1e-6
    np.testing.assert_allclose(uv[off_axis, 0], np.arccos(d[off_axis, 0] / rho[off_axis]) / np.pi, atol=1e-6)


def test_a_texture_map_plane_in_line_with_its_origin_is_refused(tmp_path):
    plane = "{origin: [0, 0, 0], point_u: [1, 0, 0], point_v: [2, 0, 0]}"
    err = material_error(tmp_path, "{model: lambert, texture: {checker: {}}}",
                         object_keys=f"    filters: [{{texture_map: {{plane: {plane}}}}}]\n")
    assert "objects[0].filters[0].texture_map" in err and "must not be in line with its origin" in err


def test_pixel_steps_pair_columns_as_gl_quads_and_fall_back_at_an_edge():
    """GL's dFdx takes the difference across the pixel's 2 × 2 quad (columns 0-1, 2-3, ...); a
    pixel whose quad partner is off the surface takes its other neighbour's difference. u = x²
    makes each pairing give a different number."""
    from pipeline.detail.steps import pixel_steps

    x = np.arange(6.0)
    uv = np.zeros((2, 6, 2))
    uv[..., 0] = x ** 2
    dx, _ = pixel_steps(uv)
    np.testing.assert_array_equal(dx[0, :, 0], [1, 1, 5, 5, 9, 9])  # quads (0, 1), (2, 3), (4, 5)
    uv[:, 3] = np.nan  # column 3 off the surface: column 2 has no quad partner, nor one ahead
    dx, _ = pixel_steps(uv)
    np.testing.assert_array_equal(dx[0, :, 0], [1, 1, 3, 0, 9, 9])  # column 2: 4 − 1, backwards
