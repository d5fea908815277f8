"""What a PyVista user meets around ``add_mesh`` / ``apply_material``: errors named by argument
instead of GLSL logs, PyVista properties that survive a material, actors that take what
shadepipe added with them, and lights switched off without a traceback."""
from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv
from pyvista import examples

import pipeline
from tests.conftest import interior


def red_pixels(image: np.ndarray) -> int:
    return int(((image[..., 0] > 200) & (image[..., 1] < 60) & (image[..., 2] < 60)).sum())


@pytest.fixture
def plotter():
    pl = pv.Plotter(off_screen=True, window_size=(240, 240))
    yield pl
    pl.close()


def test_gouraud_with_cell_scalars_is_an_error_naming_the_argument(plotter):
    """hexbeam's active scalars are a cell array: per-vertex shading has no colour per vertex."""
    with pytest.raises(pipeline.PipelineError) as err:
        pipeline.add_mesh(plotter, examples.load_hexbeam(), {"model": "phong"}, interpolation="gouraud")
    assert str(err.value).startswith("add_mesh interpolation: gouraud colours and lights at the vertices, and the actor's "
                                     "scalars 'sample_cell_scalars' are a cell array")
    assert plotter.renderer.GetActors().GetNumberOfItems() == 0
    actor = plotter.add_mesh(examples.load_hexbeam(), smooth_shading=True)
    with pytest.raises(pipeline.PipelineError, match=r"^apply_material interpolation: gouraud .* cell array"):
        pipeline.apply_material(actor, {"model": "phong"}, renderer=plotter, interpolation="gouraud")


@pytest.mark.parametrize("interpolation", ["phong", "flat"])
def test_cell_scalars_shade_per_pixel_and_per_face(plotter, interpolation, capfd):
    pipeline.add_mesh(plotter, examples.load_hexbeam(), {"model": "phong"}, interpolation=interpolation)
    image = plotter.screenshot()
    assert len(np.unique(image.reshape(-1, 3), axis=0)) > 20  # the cells' colours, shaded
    assert capfd.readouterr().err == ""


@pytest.mark.parametrize("interpolation", ["phong", "gouraud", "flat"])
@pytest.mark.parametrize("color_space", ["linear", "display"])
def test_show_edges_is_drawn_under_a_material_and_follows_the_property(plotter, interpolation, color_space):
    """Measured at 240 px: 2,000–4,600 pure red pixels with edges, 0 without, in every interpolation
    (VTK's geometry shader for edges carries the per-vertex colours through)."""
    actor = pipeline.add_mesh(plotter, pv.Sphere(), {"model": "phong", "color": "white"}, interpolation=interpolation,
                              color_space=color_space, show_edges=True, edge_color="red")
    assert red_pixels(plotter.screenshot()) > 1000
    actor.prop.show_edges = False
    plotter.ren_win.Render()
    image = plotter.screenshot()
    assert red_pixels(image) == 0 and (image.min(axis=2) > 150).sum() > 10_000  # lit white, no black frame
    actor.prop.show_edges = True
    plotter.ren_win.Render()
    assert red_pixels(plotter.screenshot()) > 1000


def test_removing_the_actor_removes_the_lines_drawn_for_it(plotter):
    """gooch draws silhouettes and creases as line actors of their own: Plotter.remove_actor on
    the surface takes them too, at the next render."""
    actor = pipeline.add_mesh(plotter, pv.Cube(), {"model": "gooch", "color": "tan"})
    assert plotter.renderer.GetActors().GetNumberOfItems() == 3
    plotter.remove_actor(actor)
    image = plotter.screenshot()
    assert plotter.renderer.GetActors().GetNumberOfItems() == 0
    assert (image == image[0, 0]).all()


def test_a_key_light_model_with_every_light_switched_off_is_drawn_black_without_a_traceback(plotter, capfd):
    actor = plotter.add_mesh(pv.Sphere(), smooth_shading=True)
    pipeline.apply_material(actor, {"model": "gooch", "color": "tan"}, renderer=plotter)
    lit = plotter.screenshot()
    for light in plotter.renderer.lights:
        light.switch_off()
    with pytest.warns(RuntimeWarning, match="gooch shades from a key light, and the renderer has no light on"):
        plotter.ren_win.Render()
    dark = plotter.screenshot()
    sphere = interior(np.any(lit != lit[0, 0], axis=2))  # silhouettes are blended with the background
    assert sphere.sum() > 5000 and dark[sphere].max() == 0
    assert "Traceback" not in capfd.readouterr().err
    plotter.renderer.lights[0].switch_on()
    plotter.ren_win.Render()
    assert plotter.screenshot()[sphere].mean() > 40


def test_a_light_linked_twice_is_an_error():
    spec = {"lights": [{"name": "key", "type": "directional", "direction": [0, 0, -1]}],
            "objects": [{"source": {"primitive": "sphere"}, "lights": ["key", "key"]}]}
    with pytest.raises(pipeline.PipelineError) as err:
        pipeline.load(spec)
    assert str(err.value) == "<dict> objects[0].lights[1]: light 'key' is linked twice (it would light the object twice)"


def test_numpy_values_are_quoted_as_the_numbers_they_are():
    spec = {"objects": [{"source": {"primitive": "sphere"}, "material": {"model": "phong", "color": [np.float64(2.0), 0, 0]}}]}
    with pytest.raises(pipeline.PipelineError) as err:
        pipeline.load(spec)
    assert "got [2.0, 0, 0]" in str(err.value) and "np." not in str(err.value)


def test_a_lighting_false_actor_is_an_error_naming_lighting_for_a_lit_model_and_shades_unlit(plotter, capfd):
    """VTK hands an unlit actor's shaders no normals: a lit model is refused by name, never an
    invisible actor with GLSL on stderr; ``unlit`` draws the colour as PyVista does."""
    actor = plotter.add_mesh(examples.load_nut(), color="tan", lighting=False)
    with pytest.raises(pipeline.PipelineError, match=r"^apply_material actor: the actor has lighting off \(lighting=False\)"):
        pipeline.apply_material(actor, {"model": "blinn_phong"}, renderer=plotter)
    plotter.camera_position = "xy"
    plain = plotter.screenshot()
    pipeline.apply_material(actor, {"model": "unlit", "color": "tan"}, renderer=plotter, color_space="display")
    plotter.ren_win.Render()
    assert np.abs(plotter.screenshot().astype(int) - plain).max() <= 1
    assert capfd.readouterr().err == ""


def test_lighting_switched_off_later_removes_the_material_with_a_warning_and_draws_as_pyvista(plotter, capfd):
    actor = plotter.add_mesh(pv.Sphere(), color="tan", lighting=False)
    plain = plotter.screenshot()
    actor.prop.lighting = True
    pipeline.apply_material(actor, {"model": "blinn_phong"}, renderer=plotter)
    plotter.ren_win.Render()
    assert np.abs(plotter.screenshot().astype(int) - plain).max() > 40  # shaded
    actor.prop.lighting = False
    with pytest.warns(RuntimeWarning, match="lighting was switched off .* blinn_phong material is removed"):
        plotter.render()
    assert np.abs(plotter.screenshot().astype(int) - plain).max() <= 1
    assert capfd.readouterr().err == ""


def test_every_actor_in_a_loop_is_shaded_or_refused_by_name(plotter):
    """``for a in pl.renderer.actors.values(): apply_material(a, ...)`` meets scalar bars and text:
    each is a PipelineError saying it draws no surface; the mesh actor is shaded."""
    plotter.add_mesh(pv.Sphere(), scalars=pv.Sphere().points[:, 2], scalar_bar_args={"title": "z"})
    plotter.add_text("label")
    shaded, refused = 0, []
    for actor in list(plotter.renderer.actors.values()):
        try:
            pipeline.apply_material(actor, {"model": "phong"}, renderer=plotter)
            shaded += 1
        except pipeline.PipelineError as exc:
            refused.append(str(exc))
    assert shaded == 1 and len(refused) >= 2
    assert all(r.startswith("apply_material actor: expected the actor plotter.add_mesh returns; got a ") and
               r.endswith("which draws no surface") for r in refused)


@pytest.mark.parametrize("thing, words", [(None, "got None"), ("sphere", "got a str"),
                                          (pv.Sphere(), "got a mesh, not an actor: use pipeline.add_mesh")])
def test_apply_material_on_something_not_an_actor_names_the_argument(thing, words):
    with pytest.raises(pipeline.PipelineError, match=f"^apply_material actor: expected the actor plotter.add_mesh returns; {words}"):
        pipeline.apply_material(thing, {"model": "phong"})


def test_an_actor_without_a_mapper_is_refused():
    from vtkmodules.vtkRenderingCore import vtkActor

    with pytest.raises(pipeline.PipelineError, match="^apply_material actor: the actor has no mapper: it draws no surface"):
        pipeline.apply_material(vtkActor(), {"model": "phong"})


def test_a_material_in_a_subplot_stays_in_the_subplot_that_holds_the_actor():
    """The edge lines, lights and shader of gooch go to the actor's own renderer, not the active
    subplot: the right-hand subplot's pixels do not change."""
    pl = pv.Plotter(shape=(1, 2), off_screen=True, window_size=(320, 160))
    try:
        pl.subplot(0, 0)
        actor = pl.add_mesh(pv.Sphere())
        pl.subplot(0, 1)
        pl.add_mesh(pv.Cube(), color="tan")
        before = pl.screenshot().astype(int)
        counts = [r.GetViewProps().GetNumberOfItems() for r in pl.renderers]
        pipeline.apply_material(actor, {"model": "gooch"}, renderer=pl)
        pl.render()
        after = pl.screenshot().astype(int)
        now = [r.GetViewProps().GetNumberOfItems() for r in pl.renderers]
        assert now[0] > counts[0] and now[1] == counts[1]  # the edge lines beside the actor
        assert np.abs(after[:, 160:] - before[:, 160:]).max() == 0
        assert (after[:, :160].max(axis=2) < 40).sum() > (before[:, :160].max(axis=2) < 40).sum() + 20  # outlined
    finally:
        pl.close()


def test_show_edges_draws_its_edge_colour_as_given_in_linear_mode(plotter):
    """A mid-grey edge colour (128) is drawn 128, not re-encoded brighter: the colour is decoded
    before the linear shader's one encode."""
    pipeline.add_mesh(plotter, pv.Plane(i_resolution=4, j_resolution=4), {"model": "unlit", "color": "black"},
                      show_edges=True, edge_color=(128 / 255, 128 / 255, 128 / 255), line_width=5)
    plotter.set_background("black")
    plotter.camera_position = "xy"
    image = plotter.screenshot().astype(int)
    grey = image[(image.max(axis=2) > 60) & (np.ptp(image, axis=2) <= 2)]
    assert len(grey) > 500
    assert np.abs(np.median(grey, axis=0) - 128).max() <= 1


def test_shadows_are_beyond_local_illumination_a_warning_names_the_actor():
    """enable_shadows before or after apply_material: one RuntimeWarning naming the actor (at
    the call, or at the first render with shadows), and the actor still drawn."""
    pl = pv.Plotter(off_screen=True, window_size=(100, 100))
    try:
        actor = pl.add_mesh(pv.Sphere(), color="tan", name="ball")
        pl.add_mesh(pv.Plane(center=(0, 0, -0.6), i_size=3, j_size=3))
        pl.enable_shadows()
        with pytest.warns(RuntimeWarning, match="draws shadows .* actor 'ball' is shaded as if nothing came between"):
            pipeline.apply_material(actor, {"model": "phong"}, renderer=pl)
        pipeline.remove_material(actor)
        pl.disable_shadows()
        pipeline.apply_material(actor, {"model": "phong"}, renderer=pl)
        pl.enable_shadows()
        with pytest.warns(RuntimeWarning, match="actor 'ball'"):
            pl.ren_win.Render()
        image = pl.screenshot().astype(int)
        assert (image[..., 0] > image[..., 2] + 40).sum() > 150  # the tan ball, shaded (the plane is grey-blue)
    finally:
        pl.close()
