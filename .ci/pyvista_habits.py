"""A PyVista user's first hour, as CI runs it (from .ci/first_hour.py, in the fresh environment):
one ordinary plotting script that uses each PyVista habit docs/python.md describes, with
shadepipe dropped in. Exits non-zero on an unexpected error, warning text or picture.
"""
from __future__ import annotations

import sys
import warnings
from pathlib import Path

import numpy as np
import pymeshlab
import pyvista as pv

import shadepipe


def shot(pl: pv.Plotter) -> np.ndarray:
    pl.ren_win.Render()
    return pl.screenshot(return_img=True)[..., :3].astype(int)


def check(ok: bool, what: str) -> None:
    print(f"{'ok  ' if ok else 'FAIL'} {what}")
    if not ok:
        sys.exit(1)


def main() -> None:
    pl = pv.Plotter(off_screen=True, window_size=(200, 150))
    actor = pl.add_mesh(pv.Sphere(), color="tan", ambient=0.3, specular=0.5, specular_power=30)
    shadepipe.apply_material(actor, {"model": "phong"}, renderer=pl)
    tan = shot(pl)
    actor.prop.color = "red"  # followed at the next render
    red = shot(pl)
    check(red[..., 0].sum() > tan[..., 0].sum() and red[..., 2].sum() < tan[..., 2].sum(), "the actor's colour, changed later")

    flat = pl.add_mesh(pv.Cube(center=(2, 0, 0)), color="white", lighting=False)
    try:
        shadepipe.apply_material(flat, {"model": "blinn_phong"}, renderer=pl)
        check(False, "lighting=False refused")
    except shadepipe.PipelineError as exc:
        check("lighting=False" in str(exc), "lighting=False refused, named")

    pl.add_scalar_bar()  # a loop over every actor meets 2D actors too
    for a in list(pl.renderer.actors.values()):
        try:
            shadepipe.apply_material(a, {"model": "lambert"}, renderer=pl)
        except shadepipe.PipelineError as exc:
            check("draws no surface" in str(exc) or "lighting=False" in str(exc) or "already" in str(exc), f"loop: {exc}")
    pl.close()

    pl = pv.Plotter(off_screen=True, window_size=(200, 150))
    points = pl.add_mesh(pv.PolyData(np.random.default_rng(0).random((20, 3))), render_points_as_spheres=True, point_size=20)
    shadepipe.apply_material(points, {"model": "blinn_phong", "color": "steelblue"}, renderer=pl)
    tubes = pl.add_mesh(pv.Spline(np.c_[np.linspace(0, 1, 9), np.sin(np.linspace(0, 3, 9)), np.zeros(9)]),
                        render_lines_as_tubes=True, line_width=10)
    shadepipe.apply_material(tubes, {"model": "phong", "color": "gold"}, renderer=pl)
    check(np.any(shot(pl) != shot(pl)[0, 0]), "points as spheres and lines as tubes, shaded")
    light = pv.Light(position=(0, 0, 5), positional=True, light_type="scene light")
    pl.add_light(light)
    shot(pl)
    light.attenuation_values = (1, 0.5, 0.1)
    with warnings.catch_warnings(record=True) as said:
        warnings.simplefilter("always")
        shot(pl)
    check(len({str(w.message) for w in said}) == 1 and "renderer.lights[5]" in str(said[0].message),
          "a light changed later: one warning naming it")
    pl.close()

    pl = pv.Plotter(off_screen=True, window_size=(300, 150), shape=(1, 2))
    pl.subplot(0, 0)
    left = pl.add_mesh(pv.Sphere(), color="tan")
    pl.subplot(0, 1)
    pl.add_mesh(pv.Cube())
    shadepipe.apply_material(left, {"model": "gooch"}, renderer=pl)
    image = shot(pl)
    check(np.any(image[:, :150] != image[0, 0]), "subplots: the material in the actor's own renderer")
    pl.close()

    airplane = pv.read(Path(pymeshlab.__file__).parent / "tests" / "sample_meshes" / "colored_airplane.ply")
    shots = []
    for material in (None, {"model": "lambert"}):
        pl = pv.Plotter(off_screen=True, window_size=(200, 150))
        a = pl.add_mesh(airplane, scalars="RGBA", rgb=True)
        if material:
            shadepipe.apply_material(a, material, renderer=pl, color_space="display")
        pl.camera_position = "xy"
        shots.append(shot(pl))
        pl.close()
    check(np.abs(shots[0] - shots[1]).max() <= 2, "RGBA vertex colours as PyVista draws them")

    pl = pv.Plotter(off_screen=True, window_size=(200, 150))
    pl.enable_shadows()
    shadowed = pl.add_mesh(pv.Sphere(), color="tan")
    with warnings.catch_warnings(record=True) as said:
        warnings.simplefilter("always")
        shadepipe.apply_material(shadowed, {"model": "lambert"}, renderer=pl)
        shot(pl)
    check(any("shadow" in str(w.message) for w in said), "shadows: a warning naming the actor")
    pl.close()


if __name__ == "__main__":
    main()
