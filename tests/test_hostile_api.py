"""The Python API given what it cannot shade, and errors found while it renders: a grid actor
under gooch and a MultiBlock given to add_mesh (raw AttributeErrors before: now drawn), None or
a string given to add_mesh, an actor whose points are all NaN or 1e-30 across (a blank picture
before), and an error inside the render observer (a traceback VTK printed before)."""
from __future__ import annotations

import warnings

import numpy as np
import pytest
import pyvista as pv
import vtk

import pipeline


def plotter() -> pv.Plotter:
    pl = pv.Plotter(off_screen=True, window_size=(80, 60))
    pl.ren_win.SetMultiSamples(0)
    return pl


def colours(pl: pv.Plotter) -> int:
    pl.ren_win.Render()
    return len(np.unique(pl.screenshot(return_img=True)[..., :3].reshape(-1, 3), axis=0))


def test_gooch_on_a_grid_actor_draws_it_with_its_outer_surfaces_edges():
    pl = plotter()
    actor = pl.add_mesh(pv.ImageData(dimensions=(3, 3, 3)).cast_to_unstructured_grid())
    pipeline.apply_material(actor, {"model": "gooch"}, renderer=pl)
    assert len(pl.renderer.actors) == 3  # the grid, its silhouette and its creases
    assert colours(pl) >= 4  # the background, cool and warm faces, black lines
    pl.close()


def test_add_mesh_of_a_multiblock_draws_its_blocks_combined():
    pl = plotter()
    actor = pipeline.add_mesh(pl, pv.MultiBlock([pv.Sphere(), pv.Cube(center=(2, 0, 0))]), {"model": "lambert"})
    assert actor.mapper.dataset.n_cells == pv.Sphere().n_cells + pv.Cube().triangulate().n_cells
    assert colours(pl) > 5
    pl.close()


@pytest.mark.parametrize("mesh, what", [(None, "None"), ("sphere.ply", "a str")])
def test_add_mesh_of_something_not_a_dataset_is_an_error_naming_mesh(mesh, what):
    with pytest.raises(pipeline.PipelineError) as error:
        pipeline.add_mesh(plotter(), mesh, {"model": "lambert"})
    assert str(error.value) == f"add_mesh mesh: expected a PyVista or VTK dataset (pyvista.PolyData, a grid, a MultiBlock), got {what}"


@pytest.mark.parametrize("change, message", [
    (lambda m: m.points.__setitem__(slice(None), np.nan), "the mesh has 842 point(s) with non-finite coordinates"),
    (lambda m: m.points.__imul__(1e-30), "the mesh is 1e-30 across; at least 1e-15 is drawn (scale it up, e.g. mesh.scale(...))"),
])
def test_an_actor_a_pipeline_file_would_refuse_is_refused(change, message):
    mesh = pv.Sphere()
    change(mesh)
    pl = plotter()
    with pytest.raises(pipeline.PipelineError) as error:
        pipeline.apply_material(pl.add_mesh(mesh), {"model": "lambert"}, renderer=pl)
    assert str(error.value) == f"apply_material actor: {message}"


def rendered_with(case: str, model: str, capfd) -> tuple[list[str], str]:
    """The RuntimeWarnings and stderr of a render after ``case`` changed an applied actor."""
    pl = plotter()
    actor = pl.add_mesh(pv.Sphere(), name="ball")
    pipeline.apply_material(actor, {"model": model}, renderer=pl)
    if case == "zero scale":
        actor.scale = (0, 0, 0)
    else:  # show_edges switched on while the only light is not one shadepipe reads
        pl.remove_all_lights()
        light = vtk.vtkLight()
        light.SetIntensity(np.nan)
        pl.renderer.AddLight(light)
        actor.prop.show_edges = True
    capfd.readouterr()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        pl.ren_win.Render()
    pl.close()
    return [str(w.message) for w in caught if w.category is RuntimeWarning], capfd.readouterr().err


def test_an_error_in_the_render_observer_is_one_warning_naming_the_actor(capfd):
    """anisotropic's tangent through a zero scale: NaN uniforms and NumPy's warning before."""
    said, err = rendered_with("zero scale", "anisotropic", capfd)
    assert said == ["apply_material: actor 'ball': a transform maps a direction to [0.0, 0.0, 0.0], which has none "
                    "(a scale of 0?); the last good shader is kept"]
    assert err == ""


def test_show_edges_switched_under_a_light_no_type_reads_keeps_the_last_lights(capfd):
    """Before: a PipelineError raised in the observer, printed by VTK as a traceback."""
    said, err = rendered_with("edges", "blinn_phong", capfd)
    assert said == ["apply_material renderer.lights[0]: intensity: Input should be a finite number; the last good lights are kept"]
    assert "Traceback" not in err and "ERR|" not in err
