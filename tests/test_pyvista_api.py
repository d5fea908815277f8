"""shadepipe in ordinary PyVista code: pipeline.add_mesh, several models in one plotter, and a
Scene's plotter handed to a user who adds meshes, text and a scalar bar.

Each API result is compared with the pipeline file that says the same thing: same mesh, same
camera, same lights, so the same pixels (measured: max 0–1 levels; bound 1, 8-bit rounding).
"""
from pathlib import Path

import numpy as np
import pymeshlab
import pytest
import pyvista as pv

import pipeline

SIZE = (160, 120)
CAMERA = {"position": [0, 0.5, 6], "focal_point": [0, 0, 0], "view_up": [0, 1, 0], "view_angle": 30}
LIGHTS = [{"name": "key", "type": "directional", "direction": [-1, -1, -1]},
          {"name": "fill", "type": "point", "position": [-2, 1, 2], "color": "lightyellow", "falloff": "inverse",
           "intensity": 2}]
NO_EDGES = {"silhouette": False, "crease": False}
OBJECTS = [  # three models side by side
    {"source": {"primitive": "sphere", "radius": 0.8, "resolution": 48}, "transform": {"translate": [-1.8, 0, 0]},
     "material": {"model": "gooch", "color": "tan"}, "edges": NO_EDGES},
    {"source": {"primitive": "torus", "ring_radius": 0.6, "cross_section_radius": 0.25, "resolution": 48},
     "transform": {"rotate": [70, 0, 0]}, "filters": [{"clean": {}}, {"normals": {"crease_angle": 30}}],
     "material": {"model": "phong", "color": "steelblue", "specular": 0.6, "shininess": 30}},
    {"source": {"primitive": "cube", "size": 1.0}, "transform": {"translate": [1.8, 0, 0], "rotate": [30, 40, 0]},
     "interpolation": "flat", "material": {"model": "blinn_phong", "color": "indianred"}},
]


def scene(objects, lights=LIGHTS) -> pipeline.Scene:
    return pipeline.load({"render": {"size": list(SIZE), "background": "black"}, "camera": CAMERA,
                          "lights": lights, "objects": objects})


def user_plotter() -> pv.Plotter:
    pl = pv.Plotter(off_screen=True, window_size=SIZE, lighting=None)
    pl.ren_win.SetMultiSamples(0)
    pl.set_background("black")
    return pl


def set_camera(pl: pv.Plotter) -> None:
    pl.camera_position = [CAMERA["position"], CAMERA["focal_point"], CAMERA["view_up"]]
    pl.camera.view_angle = CAMERA["view_angle"]
    pl.reset_camera_clipping_range()


def shot(pl: pv.Plotter) -> np.ndarray:
    pl.ren_win.Render()
    return pl.screenshot(return_img=True)[..., :3].astype(int)


def untransformed_source(obj: dict) -> pv.PolyData:
    """The object's mesh as a user would have it: the primitive, transformed, no filters."""
    bare = dict(obj, filters=[], interpolation="phong", material={"model": "unlit"})
    mesh = pipeline.load({"objects": [bare]}).objects[0].mesh
    mesh.point_data.clear()
    return mesh


def test_add_mesh_with_filters_and_several_models_gives_the_pipeline_files_pixels():
    expected = scene(OBJECTS).render().astype(int)
    pl = user_plotter()
    actors = []
    for obj in OBJECTS:
        actor = pipeline.add_mesh(pl, untransformed_source(obj), obj["material"], filters=obj.get("filters"),
                                  interpolation=obj.get("interpolation", "phong"), lights=LIGHTS, edges=obj.get("edges"))
        actors.append(actor)
    assert all(isinstance(a, pv.Actor) for a in actors) and len(pl.renderer.actors) == 3
    set_camera(pl)
    got = shot(pl)
    pl.close()
    assert (expected > 0).mean() > 0.1
    assert np.abs(got - expected).max() <= 1


def test_add_mesh_is_lit_by_the_plotters_lights_by_default():
    """Plotter lights equal to the file's lights (pyvista.Light, world frame) give the file's pixels."""
    obj = OBJECTS[1]
    expected = scene([obj]).render().astype(int)
    pl = user_plotter()
    key = pv.Light(light_type="scene light", position=(1, 1, 1), focal_point=(0, 0, 0))
    fill = pv.Light(light_type="scene light", position=(-2, 1, 2), color="lightyellow", intensity=2, positional=True,
                    cone_angle=180)
    fill.attenuation_values = (0, 1, 0)  # inverse
    pl.add_light(key)
    pl.add_light(fill)
    pipeline.add_mesh(pl, untransformed_source(obj), obj["material"], filters=obj["filters"])
    set_camera(pl)
    got = shot(pl)
    pl.close()
    assert np.abs(got - expected).max() <= 1


def test_a_scenes_plotter_takes_a_users_second_mesh_text_and_scalar_bar():
    """The user's add_mesh reads the scene's lights from its plotter (Scene.plotter adds them as
    VTK lights), so the two-object picture equals the two-object file; text and a scalar bar
    added on top change only their own corners. Among a plotter's lights a gooch object's key
    is the brightest (docs/models.md#gooch), here the fill: the file says so by linking it first."""
    first, second = OBJECTS[1], dict(OBJECTS[0], lights=["fill", "key"])
    both = scene([first, second]).render().astype(int)
    pl = scene([first]).plotter()
    pipeline.add_mesh(pl, untransformed_source(OBJECTS[0]), second["material"], edges=second["edges"])
    got = shot(pl)
    assert np.abs(got - both).max() <= 1
    bar_mesh = pv.Plane(center=(0, -5, 0), i_size=0.1, j_size=0.1)  # off screen: only its scalar bar shows
    bar_mesh["height"] = np.linspace(0, 1, bar_mesh.n_points)
    pl.add_mesh(bar_mesh, scalars="height", scalar_bar_args={"title": "height", "vertical": True})
    pl.add_text("shadepipe", position="upper_left", font_size=8, color="white")
    annotated = shot(pl)
    changed = np.abs(annotated - both).max(axis=-1) > 1
    h, w = changed.shape
    assert changed[: h // 4, : w // 2].any(), "no text in the upper left"
    assert changed[:, 3 * w // 4:].any(), "no scalar bar at the right"
    middle = np.s_[h // 4: 3 * h // 4, w // 4: 2 * w // 3]
    assert not changed[middle].any()  # the shaded objects are untouched
    image = pl.screenshot(return_img=True)
    assert image.shape[:2] == (SIZE[1], SIZE[0])
    pl.close()


def test_a_users_vtk_lit_mesh_in_a_scenes_plotter_is_lit_by_the_scenes_lights():
    """A plain PyVista mesh in Scene.plotter() is lit by VTK with the scene's lights: in
    display mode it equals the same object shaded by shadepipe's phong."""
    obj = dict(OBJECTS[1], material={"model": "phong", "color": "steelblue", "ambient": 0, "specular": 0.6,
                                     "shininess": 30})
    spec = {"render": {"size": list(SIZE), "background": "black", "color_space": "display"}, "camera": CAMERA,
            "lights": LIGHTS, "objects": [obj]}
    expected = pipeline.load(spec).render().astype(int)
    spec_empty = dict(spec, objects=[dict(obj, transform={"translate": [0, 40, 0]})])  # the scene's own object off view
    pl = pipeline.load(spec_empty).plotter()
    mesh = scene([obj]).objects[0].mesh
    actor = pl.add_mesh(mesh, color=pipeline.values.colors.parse_color("steelblue").encoded, smooth_shading=True, ambient=0.0,
                        specular=0.6, specular_power=30)
    actor.prop.specular_color = "white"
    set_camera(pl)
    got = shot(pl)
    pl.close()
    assert np.abs(got - expected).max() <= 1


def test_add_mesh_draws_a_gooch_objects_edges_as_the_file_does():
    """gooch defaults to silhouettes and creases, in add_mesh as in a pipeline file: same pixels."""
    obj = {"source": {"primitive": "cube", "size": 1.2}, "transform": {"rotate": [25, 35, 0]},
           "material": {"model": "gooch", "color": "tan"}}
    expected = scene([obj]).render().astype(int)
    pl = user_plotter()
    pipeline.add_mesh(pl, untransformed_source(obj), obj["material"], lights=LIGHTS)
    assert len(pl.renderer.actors) == 3  # the surface, its creases, its silhouette
    set_camera(pl)
    got = shot(pl)
    pl.close()
    assert (expected == 0).all(axis=-1).mean() < 0.95
    assert np.abs(got - expected).max() <= 1


def test_add_mesh_contours_a_volume_as_a_pipeline_file_does():
    """A volume's dataset filters run before the surface exists, as in a file's filters."""
    grid = pv.ImageData(dimensions=(40, 40, 40), spacing=(0.075,) * 3, origin=(-1.5,) * 3)
    grid["distance"] = np.linalg.norm(grid.points, axis=1)
    pl = user_plotter()
    actor = pipeline.add_mesh(pl, grid, {"model": "lambert", "color": "tan"}, lights=LIGHTS,
                              filters=[{"contour": {"array": "distance", "values": [1.0]}}])
    surface = pv.wrap(actor.GetMapper().GetInput())
    assert np.allclose(np.linalg.norm(surface.points, axis=1), 1.0, atol=0.02)
    assert (np.sum(surface.point_data["Normals"] * surface.points, axis=1) > 0).all()  # outwards
    set_camera(pl)
    assert (shot(pl).max(axis=-1) > 40).mean() > 0.05
    box = pv.wrap(pipeline.add_mesh(pl, grid, {"model": "lambert"}).GetMapper().GetInput())  # no filter: its outer surface
    assert box.n_cells == grid.extract_surface(algorithm="dataset_surface").triangulate().n_cells and "distance" in box.point_data
    pl.close()


def test_add_mesh_input_errors_name_the_argument():
    pl = user_plotter()
    with pytest.raises(pipeline.PipelineError, match=r"add_mesh filters\[0\]"):
        pipeline.add_mesh(pl, pv.Sphere(), {"model": "lambert"}, filters=[{"smoothen": {}}])
    with pytest.raises(pipeline.PipelineError, match=r"add_mesh filters\[0\]\.normals\.crease_angle"):
        pipeline.add_mesh(pl, pv.Sphere(), {"model": "lambert"}, filters=[{"normals": {"crease_angle": -3}}])
    with pytest.raises(pipeline.PipelineError, match="add_mesh material.shininess"):
        pipeline.add_mesh(pl, pv.Sphere(), {"model": "phong", "shininess": -1})
    with pytest.raises(pipeline.PipelineError, match="add_mesh edges.width"):
        pipeline.add_mesh(pl, pv.Sphere(), edges={"width": -1})
    with pytest.raises(pipeline.PipelineError, match="add_mesh interpolation: expected"):
        pipeline.add_mesh(pl, pv.Sphere(), interpolation="smooth")
    assert len(pl.renderer.actors) == 0  # nothing half-added
    pl.close()


@pytest.mark.parametrize("model", ["lambert", "blinn_phong"])
def test_apply_material_lights_an_open_isosurface_on_both_sides_as_pyvista_does(model):
    """An open isosurface of pv.Wavelet() in a plain PyVista plotter: PyVista alone lights both
    sides; so does apply_material by default; two_sided=False shows the dark back faces."""
    sheet = pv.Wavelet().contour([100, 200], scalars="RTData")
    dark = {}
    for two_sided in (None, False):
        pl = pv.Plotter(off_screen=True, window_size=SIZE, lighting="none")
        pl.add_light(pv.Light(light_type="headlight"))
        pl.set_background([0.3, 0.3, 0.3])
        actor = pl.add_mesh(sheet, color="tan")
        pipeline.apply_material(actor, {"model": model, "color": "tan"}, renderer=pl, edges=NO_EDGES,  # edge lines are black
                                **({} if two_sided is None else {"two_sided": False}))
        image = shot(pl)
        pl.close()
        seen = np.any(image != image[0, 0], axis=2)
        dark[two_sided] = (image.max(axis=2) < 10)[seen].mean()
    assert dark[None] < 0.02 and dark[False] > 0.15, dark


AIRPLANE = Path(pymeshlab.__file__).parent / "tests" / "sample_meshes" / "colored_airplane.ply"  # RGBA, some alpha 254


def vertex_coloured_shot(mesh, scalars, material=None, **options) -> np.ndarray:
    pl = pv.Plotter(off_screen=True, window_size=(300, 200))
    if options.get("interpolation") == "flat":
        pipeline.add_mesh(pl, mesh, material, scalars=scalars, rgb=True, **options)
    else:
        actor = pl.add_mesh(mesh, scalars=scalars, rgb=True)
        if material is not None:
            pipeline.apply_material(actor, material, renderer=pl, **options)
    pl.camera_position = "xy"
    image = shot(pl)
    pl.close()
    return image


@pytest.mark.parametrize("scalars", ["RGBA", "RGB"])
def test_vertex_colours_match_pyvista_rgba_too(scalars):
    """pymeshlab's coloured airplane, its RGBA (alpha 254 on some vertices, so VTK draws it
    translucent and back faces show) or RGB alone: lambert in display space is VTK's own
    lighting, so the picture is PyVista's to the level (one-sided back faces were 25 % darker)."""
    mesh = pv.read(AIRPLANE)
    mesh.point_data["RGB"] = np.ascontiguousarray(mesh.point_data["RGBA"][:, :3])
    peer = vertex_coloured_shot(mesh, scalars)
    ours = vertex_coloured_shot(mesh, scalars, {"model": "lambert"}, color_space="display")
    seen = np.any(peer != peer[0, 0], axis=2)
    assert seen.mean() > 0.02 and np.abs(ours - peer).max() <= 2 and abs(ours[seen].mean() - peer[seen].mean()) < 0.5
    flat = vertex_coloured_shot(mesh, scalars, {"model": "lambert"}, color_space="display", interpolation="flat")
    assert abs(flat[seen].mean() - peer[seen].mean()) < 3  # 8-bit colours averaged per face stay colours (were 0–255 floats: white)
