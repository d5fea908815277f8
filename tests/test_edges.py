"""Edge lines: crease edges where faces meet at a sharp angle, silhouettes that follow the camera."""
import itertools

import numpy as np
from scipy import ndimage

import pipeline
from pipeline.reference.rays import project_points

RED = np.array([255, 0, 0])


def scene(source, edges, camera=None, size=(240, 180), **obj):
    return pipeline.load({
        "render": {"size": list(size), "background": "white"},
        "camera": camera or {"position": [2.5, 2.0, 3.5], "focal_point": [0, 0, 0]},
        "objects": [{"source": source, "material": {"model": "lambert", "color": "lightgray"},
                     "edges": dict(edges, color="red"), **obj}],
    })


def red(img):
    return np.all(img == RED, axis=2)


def test_cube_crease_edges_lie_on_its_visible_edges():
    s = scene({"primitive": "cube", "size": 1}, {"crease": True, "width": 2})
    img = s.render()
    w, h = s.size()
    cam = s.camera()
    corners = np.array(list(itertools.product([-0.5, 0.5], repeat=3)))
    # the camera sees the +x, +y, +z faces: every edge with a corner at (+,+,+) or on two seen faces
    visible = [(a, b) for a, b in itertools.combinations(corners, 2)
               if np.count_nonzero(a != b) == 1 and np.count_nonzero((a + b) / 2 == 0.5) >= 1]
    assert len(visible) == 9
    near_red = ndimage.binary_dilation(red(img), iterations=1)
    for a, b in visible:
        pts = project_points(cam, w, h, [a + t * (b - a) for t in np.linspace(0.15, 0.85, 8)])
        cols, rows = np.rint(pts).astype(int).T
        assert near_red[rows, cols].all(), (a, b)
    assert red(img).sum() > 300
    plain = scene({"primitive": "cube", "size": 1}, {"crease": False}).render()
    assert not red(plain).any()


def test_sphere_silhouette_is_its_outline():
    s = scene({"primitive": "sphere", "radius": 1, "resolution": 64}, {"silhouette": True, "width": 1},
              camera={"position": [0, 0, 5], "focal_point": [0, 0, 0]})
    img = s.render()
    w, h = s.size()
    rows, cols = np.nonzero(red(img))
    centre = project_points(s.camera(), w, h, [[0, 0, 0]])[0]
    radius_px = np.hypot(cols - centre[0], rows - centre[1])
    expected = (h / 2) * np.tan(np.arcsin(1 / 5)) / np.tan(np.radians(15))  # outline of the exact sphere
    assert np.abs(radius_px - expected).max() < 2.5
    assert len(rows) > 0.8 * 2 * np.pi * expected
    assert not red(img)[int(centre[1]) - 20:int(centre[1]) + 20, int(centre[0]) - 20:int(centre[0]) + 20].any()


def test_silhouette_follows_the_camera():
    """An ellipsoid seen from two sides: the red outline hugs the object's outline in both views."""
    s = scene({"primitive": "sphere", "radius": 1, "resolution": 64}, {"silhouette": True, "width": 2},
              camera={"position": [0, 0, 7], "focal_point": [0, 0, 0]}, transform={"scale": [2, 0.7, 0.7]})
    pl = s.plotter()
    outlines = []
    for _ in range(2):
        pl.ren_win.Render()
        img = pl.screenshot(return_img=True)
        covered = np.any(img != 255, axis=2)
        border = covered & ~ndimage.binary_erosion(covered)
        on_line = ndimage.binary_dilation(red(img), iterations=2)
        assert on_line[border].mean() > 0.95
        outlines.append(covered.sum())
        pl.camera.Azimuth(90)
    pl.close()
    assert outlines[1] < 0.6 * outlines[0]  # end-on, the ellipsoid's outline is a small circle


def test_lighting_replacements_stay_off_the_edge_lines():
    s = scene({"primitive": "cube"}, {"crease": True, "silhouette": True})
    pl = s.plotter()
    actors = pl.renderer.GetActors()
    replaced = [actors.GetItemAsObject(i).GetShaderProperty().GetNumberOfShaderReplacements() for i in range(actors.GetNumberOfItems())]
    pl.close()
    assert len(replaced) == 3 and replaced[0] > 0 and replaced[1:] == [0, 0]


def test_nut_crease_edges_follow_the_crease_angle():
    def count(angle):
        return red(pipeline.load({
            "render": {"size": [320, 240], "background": "white"},
            "objects": [{"source": {"file": "examples/nut.ply", "package": "pyvista"},
                         "transform": {"rotate": [-60, 0, 20]},
                         "filters": [{"normals": {"crease_angle": angle}}],
                         "material": {"model": "lambert"}, "edges": {"crease": True, "color": "red"}}],
        }).render()).sum()

    sharp, never = count(30), count(180)
    assert sharp > 500  # the hexagon's and the bore's machined edges
    assert never == 0
