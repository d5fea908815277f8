"""Points drawn as spheres and lines drawn as tubes, through PyVista's own API.

A big sphere impostor (one point) and a straight tube seen side on, shaded by apply_material,
against a float64 sphere and cylinder computed here per pixel from the plotter's camera: VTK's
sphere is view-aligned, its normal ``(x, y, √(1 − x² − y²))`` in the point sprite's coordinates
(``x, y`` in −1..1 across the sprite, ``point_size`` pixels wide); a side-on tube's normal turns
across its width only, ``(0, y, √(1 − y²))``; the lit point is the centre (axis) plus the radius
(half the size, in view units at its distance) times the normal. A point light and a perspective
camera make the lit point and the viewer direction count. Then VTK's own lighting of the same
impostors (``color_space="display"``, a directional light, a parallel camera, where VTK's lit
centre changes nothing): the same pixels to a level. Measured on llvmpipe: ΔE00 0 on every
interior pixel, both impostors, both projections (lit at the centre, as VTK lights it, the
perspective sphere would be at mean 6.1, p99 20.7); against VTK 0 levels, but 1 level on 11 % of
the phong tube's pixels. Plain points, plain lines and mixed meshes are errors saying what to set.
"""
from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv
from scipy import ndimage

import pipeline
from pipeline.config.material import parse_settings
from pipeline.lighting import get_model
from pipeline.lighting.evaluate import evaluate, surface_record
from pipeline.reference.metric import delta_e
from pipeline.values.colors import encode_output, parse_color
from tests.conftest import REFERENCE_MEAN, REFERENCE_P99

SIZE = 160
MATERIAL = {"model": "blinn_phong", "color": "tan", "ambient": 0.0, "specular": 0.6, "shininess": 24}
LIGHTS = [{"type": "point", "position": [1.5, 2.0, 2.5], "intensity": 0.9},
          {"type": "directional", "direction": [1, 0.3, -1], "color": "lightblue", "intensity": 0.4}]
CENTRE = (0.4, -0.3, 0.2)  # off the view axis, so that perspective counts


def plotter(parallel: bool = False) -> pv.Plotter:
    pl = pv.Plotter(off_screen=True, window_size=(SIZE, SIZE), lighting=None)
    pl.ren_win.SetMultiSamples(0)  # pixels are compared
    pl.set_background("black")
    pl.camera_position = [(0, 0, 5), (0, 0, 0), (0, 1, 0)]
    pl.camera.view_angle = 30
    if parallel:
        pl.camera.enable_parallel_projection()
        pl.camera.parallel_scale = 1.5
    pl.camera.clipping_range = (1, 10)
    return pl


def shot(pl: pv.Plotter) -> np.ndarray:
    pl.ren_win.Render()  # screenshot() alone may return the previous frame
    return pl.screenshot(return_img=True)[..., :3].astype(int)


def sphere_actor(pl: pv.Plotter, size: int, centre=CENTRE, **kwargs) -> pv.Actor:
    return pl.add_mesh(pv.PolyData(np.array([centre], dtype=float)), render_points_as_spheres=True, point_size=size,
                       **kwargs)


def tube_actor(pl: pv.Plotter, width: int, **kwargs) -> pv.Actor:
    line = pv.Line((-2, 0.2, 0), (2, 0.2, 0))
    line.clear_data()  # not coloured by its Distance array
    return pl.add_mesh(line, render_lines_as_tubes=True, line_width=width, **kwargs)


class Camera:
    """The plotter's camera in float64: view matrix, projection scales, pixel size at a depth."""

    def __init__(self, pl: pv.Plotter):
        cam = pl.camera
        self.view = pv.array_from_vtkmatrix(cam.GetViewTransformMatrix())
        self.parallel = bool(cam.GetParallelProjection())
        self.scale = cam.parallel_scale
        self.tan = np.tan(np.radians(cam.view_angle) / 2)

    def to_view(self, point) -> np.ndarray:
        return (self.view @ np.append(point, 1.0))[:3]

    def pixel(self, depth: float) -> float:
        """The side of a pixel, in view units, at distance ``depth`` from the eye."""
        return 2 * (self.scale if self.parallel else depth * self.tan) / SIZE

    def window(self, p_view: np.ndarray) -> np.ndarray:
        """Window coordinates (x right, y up, in pixels) of a view-space point."""
        return SIZE / 2 + p_view[:2] / self.pixel(-p_view[2])


def pixel_centres() -> tuple[np.ndarray, np.ndarray]:
    """Window x and y of each pixel's centre, as screenshot rows (row 0 at the top) hold them."""
    rows, cols = np.mgrid[0:SIZE, 0:SIZE]
    return cols + 0.5, SIZE - rows - 0.5


def reference(cam: Camera, n_view: np.ndarray, p_view: np.ndarray, color_space: str = "linear") -> np.ndarray:
    """8-bit pixels of MATERIAL under LIGHTS at view-space normals and points ``(N, 3)`` (float64)."""
    settings = parse_settings("test", {"material": MATERIAL, "lights": LIGHTS, "color_space": color_space})
    params, model = settings.material, get_model(settings.material.model)
    to_world = np.linalg.inv(cam.view)
    n = n_view @ to_world[:3, :3].T
    p = p_view @ to_world[:3, :3].T + to_world[:3, 3]
    v = to_world[:3, 2] if cam.parallel else to_world[:3, 3] - p  # towards the eye
    v = np.broadcast_to(v / np.linalg.norm(v, axis=-1, keepdims=True), p.shape)
    cd = np.broadcast_to(model.diffuse_color(params).values(color_space), p.shape)
    s = surface_record(model, params, n, p, v, cd)
    samples = [light.sample(p, color_space, to_world) for light in settings.object_lights()]
    return encode_output(evaluate(model, params, s, samples, color_space, np.zeros(3)), color_space).astype(int)


def sphere_reference(cam: Camera, size: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The float64 sphere impostor's pixels, where they are compared, and where it covers them."""
    centre = cam.to_view(CENTRE)
    xc, yc = cam.window(centre)
    xw, yw = pixel_centres()
    x, y = 2 * (xw - xc) / size, 2 * (yw - yc) / size  # the point sprite's coordinates
    inside = x * x + y * y < 1
    n = np.stack([x[inside], y[inside], np.sqrt(1 - x[inside] ** 2 - y[inside] ** 2)], axis=-1)
    radius = size / 2 * cam.pixel(-centre[2])
    image = np.zeros((SIZE, SIZE, 3), dtype=int)
    image[inside] = reference(cam, n, centre + radius * n)
    return image, inside, inside


def tube_reference(cam: Camera, width: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The float64 side-on cylinder's pixels (its middle half), where they are, and where it covers them."""
    axis = cam.to_view((0, 0.2, 0))
    _, yc = cam.window(axis)
    xw, yw = pixel_centres()
    y = 2 * (yw - yc) / width  # across the tube, −1..1
    footprint = np.abs(y) < 1
    inside = footprint & (np.abs(xw - SIZE / 2) < SIZE / 4)
    n = np.stack([np.zeros(inside.sum()), y[inside], np.sqrt(1 - y[inside] ** 2)], axis=-1)
    depth = -axis[2]
    on_axis = np.stack([(xw[inside] - SIZE / 2) * cam.pixel(depth), np.full(n.shape[0], axis[1]),
                        np.full(n.shape[0], axis[2])], axis=-1)
    image = np.zeros((SIZE, SIZE, 3), dtype=int)
    image[inside] = reference(cam, n, on_axis + width / 2 * cam.pixel(depth) * n)
    return image, inside, footprint


def assert_near_reference(got: np.ndarray, expected: np.ndarray, inside: np.ndarray) -> None:
    interior = ndimage.binary_erosion(inside, iterations=2)
    assert interior.sum() > 1500
    values = delta_e(got[interior], expected[interior])
    assert values.mean() < REFERENCE_MEAN and np.percentile(values, 99) < REFERENCE_P99, (values.mean(), values.max())


IMPOSTORS = {"sphere": (sphere_actor, sphere_reference, 100), "tube": (tube_actor, tube_reference, 50)}


@pytest.mark.parametrize("parallel", [False, True], ids=["perspective", "parallel"])
@pytest.mark.parametrize("impostor", IMPOSTORS)
def test_a_sphere_or_tube_is_the_float64_sphere_or_cylinder(impostor, parallel):
    draw, expect, size = IMPOSTORS[impostor]
    pl = plotter(parallel)
    pipeline.apply_material(draw(pl, size), MATERIAL, lights=LIGHTS, renderer=pl)
    got = shot(pl)
    expected, inside, footprint = expect(Camera(pl), size)
    assert_near_reference(got, expected, inside)
    assert not got[~ndimage.binary_dilation(footprint, iterations=2)].any()  # nothing beyond it
    pl.close()


@pytest.mark.parametrize("model", ["lambert", "phong"])
@pytest.mark.parametrize("draw", [lambda pl: sphere_actor(pl, 100, centre=(0, 0, 0)), lambda pl: tube_actor(pl, 50)],
                         ids=["sphere", "tube"])
def test_vtks_own_lighting_of_the_same_impostor_gives_the_same_pixels(model, draw):
    """Display mode, one directional scene light, a parallel camera: VTK lights the sphere's
    centre and the tube's axis, which moves nothing here."""
    material = {"model": model, "color": "tan", "ambient": 0.0} | ({"specular": 0.5, "shininess": 20} if model == "phong" else {})
    pl = plotter(parallel=True)
    pl.camera_position = [(0, 0, 500), (0, 0, 0), (0, 1, 0)]  # a far eye: VTK's viewer direction is the view axis
    pl.camera.clipping_range = (490, 510)
    pl.add_light(pv.Light(position=(1, 1.5, 2), focal_point=(0, 0, 0), light_type="scene light", intensity=0.9))
    pl.add_light(pv.Light(light_type="scene light", intensity=0.0))  # VTK's general path (tests/test_plotter_lights.py)
    actor = draw(pl)
    prop = actor.GetProperty()
    prop.SetColor(*parse_color("tan").encoded)
    prop.SetAmbient(0.0)
    prop.SetSpecular(0.5 if model == "phong" else 0.0)
    prop.SetSpecularColor(1.0, 1.0, 1.0)
    prop.SetSpecularPower(20)
    theirs = shot(pl)
    pipeline.apply_material(actor, material, renderer=pl, color_space="display")
    ours = shot(pl)
    assert (theirs > 0).mean() > 0.05
    assert np.abs(ours - theirs).max() <= 1  # 8-bit rounding
    pipeline.remove_material(actor)
    assert np.array_equal(shot(pl), theirs)  # VTK's own lighting again
    pl.close()


def test_pipeline_add_mesh_shades_a_point_cloud_as_spheres():
    pl = plotter()
    cloud = pv.PolyData(np.array([[-0.8, 0, 0], [0.8, 0, 0]], dtype=float))
    pipeline.add_mesh(pl, cloud, MATERIAL, lights=LIGHTS, render_points_as_spheres=True, point_size=40)
    got = shot(pl)
    assert got[:, : SIZE // 2].any() and got[:, SIZE // 2:].any()
    pl.close()


def test_a_mesh_drawn_as_points_or_wireframe_is_shaded_as_spheres_or_tubes_and_keeps_its_scalars():
    for kwargs in ({"style": "points", "render_points_as_spheres": True, "point_size": 12},
                   {"style": "wireframe", "render_lines_as_tubes": True, "line_width": 6}):
        pl = plotter()
        pl.add_light(pv.Light(position=(1, 1.5, 2), focal_point=(0, 0, 0), light_type="scene light"))
        mesh = pv.Sphere(radius=1, theta_resolution=8, phi_resolution=8)
        actor = pl.add_mesh(mesh, scalars=mesh.points[:, 0], cmap="coolwarm", show_scalar_bar=False, **kwargs)
        theirs = shot(pl)  # VTK's own lighting: lambert under a directional light lights no point but by its normal
        pipeline.apply_material(actor, {"model": "lambert", "ambient": 0.0}, renderer=pl, color_space="display")
        ours = shot(pl)
        drawn = theirs.sum(axis=-1) > 0
        assert drawn.mean() > 0.05 and np.abs(ours - theirs).max() <= 1
        blue, red = ours[drawn & (np.arange(SIZE) < SIZE / 3)], ours[drawn & (np.arange(SIZE) > 2 * SIZE / 3)]
        assert blue[:, 2].mean() > blue[:, 0].mean() and red[:, 0].mean() > red[:, 2].mean()  # the scalars' colours
        pl.close()


ERRORS = {
    "plain points": (lambda pl: pl.add_mesh(pv.PolyData(np.zeros((3, 3))), point_size=10),
                     "apply_material actor: this actor draws plain points (its mesh has 0 faces, 0 lines and 3 vertices), "
                     "which have no normal: add it with render_points_as_spheres=True"),
    "plain lines": (lambda pl: pl.add_mesh(pv.Line(), line_width=10),
                    "apply_material actor: this actor draws plain lines (its mesh has 0 faces, 1 lines and 0 vertices), "
                    "which have no normal: add it with render_lines_as_tubes=True and line_width > 1"),
    "thin tubes": (lambda pl: pl.add_mesh(pv.Line(), render_lines_as_tubes=True, line_width=1),
                   "apply_material actor: this actor draws plain lines (its mesh has 0 faces, 1 lines and 0 vertices), "
                   "which have no normal: add it with render_lines_as_tubes=True and line_width > 1"),
    "wireframe": (lambda pl: pl.add_mesh(pv.Plane(i_resolution=1, j_resolution=1), style="wireframe"),
                  "apply_material actor: this actor draws plain lines (its mesh has 1 faces, 0 lines and 0 vertices), "
                  "which have no normal: add it with render_lines_as_tubes=True and line_width > 1"),
    "surface points": (lambda pl: pl.add_mesh(pv.Plane(i_resolution=1, j_resolution=1), style="points"),
                       "apply_material actor: this actor draws plain points (its mesh has 1 faces, 0 lines and 0 "
                       "vertices), which have no normal: add it with render_points_as_spheres=True"),
    "faces and lines": (lambda pl: pl.add_mesh(pv.Plane(i_resolution=1, j_resolution=1) + pv.Line((0, 0, 1), (1, 0, 1)),
                                               render_lines_as_tubes=True, line_width=5),
                        "apply_material actor: this actor draws faces and lines (its mesh has 1 faces, 1 lines and 0 "
                        "vertices); shadepipe shades one kind a mesh: faces, points as spheres or lines as tubes"),
}


@pytest.mark.parametrize("case", ERRORS)
def test_plain_points_lines_and_wireframes_are_errors_saying_what_to_set(case):
    add, message = ERRORS[case]
    pl = plotter()
    actor = add(pl)
    with pytest.raises(pipeline.PipelineError) as caught:
        pipeline.apply_material(actor, MATERIAL, renderer=pl)
    assert str(caught.value) == message
    assert actor.GetShaderProperty().GetNumberOfShaderReplacements() == 0
    pl.close()


@pytest.mark.parametrize(("keyword", "message"), [
    ({"interpolation": "gouraud"}, "apply_material interpolation: a sphere is shaded per pixel, by the normal VTK computes "
                                   "there: use interpolation='phong', not 'gouraud'"),
    ({"interpolation_space": "screen"}, "apply_material interpolation_space: a sphere is shaded per pixel, by the normal "
                                        "VTK computes there: use interpolation_space='perspective'"),
])
def test_spheres_are_shaded_per_pixel_only(keyword, message):
    pl = plotter()
    with pytest.raises(pipeline.PipelineError) as caught:
        pipeline.apply_material(sphere_actor(pl, 20), MATERIAL, renderer=pl, **keyword)
    assert str(caught.value) == message
    pl.close()


def test_switching_the_spheres_off_later_removes_the_material():
    pl = plotter()
    actor = sphere_actor(pl, 60)
    pipeline.apply_material(actor, MATERIAL, lights=LIGHTS, renderer=pl)
    shot(pl)
    actor.prop.render_points_as_spheres = False
    with pytest.warns(RuntimeWarning, match="this actor draws plain points .* its blinn_phong material is removed"):
        shot(pl)
    assert actor.GetShaderProperty().GetNumberOfShaderReplacements() == 0
    pl.close()
