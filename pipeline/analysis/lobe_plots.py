"""A material's lobe as the polar plot, the 3D lobe and the CSV that ``shadepipe lobe`` writes (docs/cli.md#lobe).

The polar plot (matplotlib, Agg, imported only here) shows ``R(θo)`` per channel in the plane
of incidence as seen along +y (x to the right, the normal up), so the light comes in on the
right and its mirror direction lies on the left. The 3D lobe is a hemisphere of viewer
directions, each pushed out to the largest channel of its ``R`` and coloured by ``R`` divided
by that channel (its hue), rendered by shadepipe itself (lambert, a camera headlight and some
ambient, so its shape reads); a disc marks the surface, an arrow the incoming light, a thin
rod the mirror direction. :mod:`pipeline.analysis.lobe` computes the values.
"""
from __future__ import annotations

import io
import math

import numpy as np

from pipeline.analysis.lobe import (
    hemisphere,
    material_params,
    plane_direction,
    reflectance,
)

#: Decades below the peak that ``--log`` shows; smaller values (and zeros) sit at the centre.
LOG_DECADES = 4
LOBE3D_SIZE = (640, 480)
#: Where the 3D lobe is seen from: in front (−y), a little to the right and 29° above the surface.
VIEW_FROM = np.array([0.45, -1.6, 0.9])
CHANNELS = (("r", "tab:red", "-"), ("g", "tab:green", "--"), ("b", "tab:blue", ":"))


def theta_grid(step_deg: float) -> np.ndarray:
    """θo from −90 to 90 degrees every ``step_deg`` (which divides 90)."""
    half = round(90 / step_deg)
    return np.linspace(-90.0, 90.0, 2 * half + 1)


def csv_text(theta_deg: np.ndarray, values: np.ndarray) -> str:
    """``theta_out_deg,r,g,b`` and one row per θo; values as float64 round-trips them."""
    rows = [f"{t:g},{r!r},{g!r},{b!r}" for t, (r, g, b) in zip(theta_deg.tolist(), values.tolist())]
    return "\n".join(["theta_out_deg,r,g,b", *rows]) + "\n"


def _log_radius(values: np.ndarray, peak: float) -> tuple[np.ndarray, int]:
    """Decades above the floor ``10^bottom`` (``LOG_DECADES`` below the peak's decade), and ``bottom``."""
    bottom = (math.ceil(math.log10(peak)) if peak > 0 else 0) - LOG_DECADES
    return np.log10(np.maximum(values, 10.0**bottom)) - bottom, bottom


def polar_png(theta_deg: np.ndarray, values: np.ndarray, incident_deg: float, title: str, log: bool = False) -> bytes:
    """The polar plot of ``values`` ``(N, 3)`` over ``theta_deg`` as PNG bytes."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(7.5, 4.5), dpi=100)
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(projection="polar")
    ax.set_theta_zero_location("N")  # the normal up; θo > 0 (x < 0) to the left
    ax.set_thetalim(-math.pi / 2, math.pi / 2)
    peak = float(values.max())
    if log:
        radius, bottom = _log_radius(values, peak)
        ax.set_rticks(range(LOG_DECADES + 1))
        ax.set_yticklabels([f"1e{bottom + k}" for k in range(LOG_DECADES + 1)])
    else:
        radius = values
    top = float(radius.max()) * 1.08 or 1.0
    ax.set_rlim(0, top)
    angles = np.radians(theta_deg)
    for c, (name, color, style) in enumerate(CHANNELS):
        ax.plot(angles, radius[:, c], color=color, linestyle=style, linewidth=1.8, label=name)
    incident = math.radians(incident_deg)
    ax.annotate("", xy=(-incident, 0.04 * top), xytext=(-incident, top),
                arrowprops={"arrowstyle": "-|>", "mutation_scale": 18, "color": "orange", "lw": 2})
    ax.plot([], [], color="orange", lw=2, label=f"incident θi = {incident_deg:g}°")
    ax.plot([incident, incident], [0, top], color="gray", linestyle="-.", lw=1, label=f"mirror θo = {incident_deg:g}°")
    scale = "log10 R (decades)" if log else "R (linear)"
    ax.set_title(f"{title}\n{scale} against θo, degrees from n; the mirror side positive", fontsize=10)
    ax.legend(loc="upper left", bbox_to_anchor=(1.0, 0.9), fontsize=8, frameon=False)
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", bbox_inches="tight")
    return buffer.getvalue()


def lobe3d_image(material, incident_deg: float, size: tuple[int, int] = LOBE3D_SIZE) -> np.ndarray:
    """The 3D lobe rendered off-screen by shadepipe, ``(H, W, 3)`` uint8."""
    import pyvista as pv

    from pipeline.plotting.material import add_mesh
    from pipeline.vtk_side.pixels import window_pixels
    from pipeline.shaders.binding import compile_errors_raised
    from pipeline.values.colors import linear_to_srgb

    directions, faces, values = hemisphere(material, incident_deg)
    radius = values.max(axis=1, keepdims=True)
    hue = np.divide(values, radius, out=np.zeros_like(values), where=radius > 0)
    mesh = pv.PolyData(directions * np.maximum(radius, 0.0), np.hstack([np.full((len(faces), 1), 3), faces]))
    mesh.point_data["rgb"] = np.round(linear_to_srgb(np.clip(hue, 0, 1)) * 255).astype(np.uint8)
    scale = float(radius.max()) or 1.0
    l = plane_direction(incident_deg)
    mirror = l * [-1.0, 1.0, 1.0]
    arrow_end = float(reflectance(material_params(material), l, l[None]).max()) + 0.05 * scale  # just outside the lobe
    pl = pv.Plotter(off_screen=True, window_size=size, lighting=None)
    try:
        pl.ren_win.SetMultiSamples(0)
        pl.set_background("#3c4048")  # a white lobe (a metal's, a plastic's highlight) shows on it
        shaded = {"lights": [{"type": "directional", "direction": [0, 0, -1], "frame": "camera", "intensity": 0.7}],
                  "ambient": {"intensity": 0.3}}
        add_mesh(pl, mesh, {"model": "lambert", "ambient": 1.0}, two_sided=True, scalars="rgb", rgb=True,
                          edges={"silhouette": True, "color": "black"}, **shaded)
        unlit = lambda color: {"model": "unlit", "color": color}
        disc = pv.Disc(center=(0, 0, -0.002 * scale), inner=0, outer=1.25 * scale, c_res=72)
        add_mesh(pl, disc, unlit("#8c8c8c"))
        length = 1.5 * scale - arrow_end
        add_mesh(pl, pv.Arrow(start=1.5 * scale * l, direction=-l, scale=length, tip_length=0.08 * scale / length,
                                       tip_radius=0.03 * scale / length, shaft_radius=0.012 * scale / length), unlit("orange"))
        add_mesh(pl, pv.Cylinder(center=0.7 * scale * mirror, direction=mirror, radius=0.008 * scale,
                                          height=1.4 * scale), unlit("gray"))
        focus = np.array([0.0, 0.0, 0.25 * scale])
        pl.camera_position = [focus + VIEW_FROM * scale, focus, (0, 0, 1)]  # x to the right, as the polar plot
        pl.reset_camera()
        pl.camera.zoom(1.3)
        with compile_errors_raised():
            pl.ren_win.Render()
        return window_pixels(pl.ren_win)
    finally:
        pl.close()
