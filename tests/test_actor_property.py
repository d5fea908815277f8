"""A PyVista actor's own property is its material's defaults: what ``add_mesh(color=, ambient=,
specular=, specular_power=)`` set is drawn as PyVista draws it (VTK's own Phong as the peer),
later property changes are followed, the keys a material gives win, and a property left at
PyVista's default leaves the model's."""
from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv

import pipeline

LOOK = {"color": "tan", "ambient": 0.4, "specular": 0.5, "specular_power": 30}


@pytest.fixture
def plotter():
    pl = pv.Plotter(off_screen=True, window_size=(160, 160))
    pl.ren_win.SetMultiSamples(0)
    pl.set_background("black")
    yield pl
    pl.close()


def shot(pl) -> np.ndarray:
    pl.render()
    return pl.screenshot(return_img=True).astype(int)


def test_the_actors_colour_and_material_are_drawn_as_vtk_draws_them(plotter):
    """Display colour space and VTK's headlight: shadepipe's phong with every field from the
    property is VTK's own Phong, ambient included (k_a·C_d without an ambient light).
    Measured: mean 0.001 levels, at most 17 at a handful of silhouette pixels."""
    actor = plotter.add_mesh(pv.Sphere(theta_resolution=60, phi_resolution=60), smooth_shading=True, **LOOK)
    vtk_own = shot(plotter)
    pipeline.apply_material(actor, {"model": "phong"}, renderer=plotter, color_space="display")
    ours = shot(plotter)
    diff = np.abs(ours - vtk_own).max(axis=2)
    assert diff.mean() < 0.05 and np.percentile(diff, 99.5) <= 2
    rim = ours[ours.sum(axis=2) > 0][:, 0].min()  # grazing light at the silhouette: the ambient term is left
    assert rim >= round(0.4 * 210) - 2  # k_a · tan's red, encoded (display space)


def test_a_later_property_change_is_followed_and_the_materials_own_keys_win(plotter):
    actor = plotter.add_mesh(pv.Sphere(), **LOOK)
    pipeline.apply_material(actor, {"model": "blinn_phong", "specular": 0}, renderer=plotter)
    centre = shot(plotter)[80, 80]
    assert centre[0] > centre[1] > centre[2] > 60  # tan
    actor.prop.color = "red"
    centre = shot(plotter)[80, 80]
    assert centre[0] > 150 and centre[1] < 40 and centre[2] < 40
    actor.prop.specular = 1.0  # the material gives specular 0: no highlight appears
    assert shot(plotter).min(axis=2).max() < 200


def test_add_mesh_takes_the_colour_keyword_and_a_pipeline_files_defaults_otherwise(plotter):
    actor = pipeline.add_mesh(plotter, pv.Sphere(), {"model": "phong"}, color="tan")
    centre = shot(plotter)[80, 80]
    assert centre[0] > centre[1] > centre[2]  # tan, not light blue
    material = pipeline.plotting.bind.applied_to(actor).binding.shader.uniforms
    assert material["sp_shininess"] == 32.0 and material["sp_ks"] == 0.5  # the model's, not PyVista's 100 and 0


def test_a_property_value_the_model_cannot_take_is_named_by_the_property(plotter):
    actor = plotter.add_mesh(pv.Sphere(), specular=0.5)
    actor.GetProperty().SetSpecularColor(2.0, 0.0, 0.0)  # VTK does not clamp it
    with pytest.raises(pipeline.PipelineError, match=r"^apply_material actor\.prop\.specular_color: RGB components must be in 0\.\.1"):
        pipeline.apply_material(actor, {"model": "phong"}, renderer=plotter)


def test_a_physically_based_actor_is_refused_by_name(plotter):
    actor = plotter.add_mesh(pv.Sphere(), pbr=True, metallic=0.8, roughness=0.2)
    with pytest.raises(pipeline.PipelineError, match=r"^apply_material actor: the actor is physically based \(pbr=True\)"):
        pipeline.apply_material(actor, {"model": "phong"}, renderer=plotter)


def test_a_plain_actor_keeps_the_models_defaults(plotter):
    """``add_mesh(mesh)`` leaves specular 0 and power 100 (PyVista's defaults): phong keeps its
    own k_s 0.5 and shininess 32, as in a pipeline file."""
    actor = plotter.add_mesh(pv.Sphere())
    pipeline.apply_material(actor, {"model": "phong"}, renderer=plotter)
    uniforms = pipeline.plotting.bind.applied_to(actor).binding.shader.uniforms
    assert uniforms["sp_shininess"] == 32.0 and uniforms["sp_ks"] == 0.5
