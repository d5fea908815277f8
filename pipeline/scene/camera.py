"""The camera of a scene (docs/README.md#camera): given, or fitted to the scene's bounds as VTK would.

The same :class:`Camera` drives the VTK renderer and the float64 reference renderer, so both
see the scene through identical rays.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pyvista as pv
from vtkmodules.vtkRenderingCore import vtkCamera

from pipeline.config.schema import CameraConfig

#: ``camera.view``: the direction from the focal point to the camera, and the view up, as
#: PyVista's ``Plotter.view_*`` methods set them ("-xy" is ``view_xy(negative=True)``).
VIEWS = {
    "iso": ((1.0, 1.0, 1.0), (0.0, 0.0, 1.0)),
    "xy": ((0.0, 0.0, 1.0), (0.0, 1.0, 0.0)), "-xy": ((0.0, 0.0, -1.0), (0.0, 1.0, 0.0)),
    "xz": ((0.0, -1.0, 0.0), (0.0, 0.0, 1.0)), "-xz": ((0.0, 1.0, 0.0), (0.0, 0.0, 1.0)),
    "yz": ((1.0, 0.0, 0.0), (0.0, 0.0, 1.0)), "-yz": ((-1.0, 0.0, 0.0), (0.0, 0.0, 1.0)),
    "yx": ((0.0, 0.0, -1.0), (1.0, 0.0, 0.0)), "-yx": ((0.0, 0.0, 1.0), (1.0, 0.0, 0.0)),
    "zx": ((0.0, 1.0, 0.0), (1.0, 0.0, 0.0)), "-zx": ((0.0, -1.0, 0.0), (1.0, 0.0, 0.0)),
    "zy": ((-1.0, 0.0, 0.0), (0.0, 1.0, 0.0)), "-zy": ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0)),
}


@dataclass(frozen=True)
class Camera:
    position: np.ndarray
    focal_point: np.ndarray
    view_up: np.ndarray
    parallel: bool
    view_angle: float  # degrees, vertical
    parallel_scale: float

    def view_matrix(self) -> np.ndarray:
        """World-to-view 4x4 matrix: the camera at the origin looking along −z, y up (VTK's)."""
        z = self.position - self.focal_point
        z = z / np.linalg.norm(z)
        x = np.cross(self.view_up, z)
        x = x / np.linalg.norm(x)
        y = np.cross(z, x)
        m = np.eye(4)
        m[:3, :3] = np.stack([x, y, z])
        m[:3, 3] = -m[:3, :3] @ self.position
        return m


def fit_camera(cfg: CameraConfig, bounds: np.ndarray, aspect: float) -> Camera:
    """Resolve a camera config against scene ``bounds`` (xmin, xmax, ymin, ymax, zmin, zmax).

    Omitted fields are fitted as ``vtkRenderer.ResetCamera`` does: the focal point at the
    centre of the bounds, the camera on +z of it (or along ``view``) at the distance where the
    bounding sphere fills the view angle (narrowed for portrait windows), ``parallel_scale``
    the radius (divided by the aspect ratio for portrait windows, so the sphere fits across).
    Then ``azimuth`` and ``elevation`` turn the camera about the focal point and ``zoom``
    narrows the view, exactly as ``vtkCamera.Azimuth``, ``Elevation`` and ``Zoom`` do.
    """
    b = np.asarray(bounds, dtype=np.float64).reshape(3, 2)
    centre = b.mean(axis=1)
    radius = 0.5 * float(np.linalg.norm(b[:, 1] - b[:, 0])) or 0.5
    focal = np.asarray(cfg.focal_point, dtype=np.float64) if cfg.focal_point is not None else centre
    up = np.asarray(cfg.view_up, dtype=np.float64)
    towards = np.array([0.0, 0.0, 1.0])
    if cfg.view is not None:
        towards, up = (np.asarray(v, dtype=np.float64) for v in VIEWS[cfg.view])
        towards /= np.linalg.norm(towards)
    if cfg.position is not None:
        position = np.asarray(cfg.position, dtype=np.float64)
    else:
        half = math.radians(cfg.view_angle) / 2
        if aspect < 1:
            half = math.atan(math.tan(half) * aspect)
        position = focal + towards * (radius / math.sin(half))
    forward = focal - position
    if np.linalg.norm(forward) == 0:
        raise ValueError("camera.position and camera.focal_point coincide")
    if np.linalg.norm(np.cross(forward, up)) <= 1e-12 * np.linalg.norm(forward) * np.linalg.norm(up):
        raise ValueError("camera.view_up is parallel to the viewing direction")
    # a portrait window is narrower than tall: fit the bounding sphere's width instead
    parallel_scale = cfg.parallel_scale if cfg.parallel_scale is not None else radius / min(aspect, 1.0)
    view_angle = cfg.view_angle
    if cfg.azimuth or cfg.elevation:
        position, up = _orbit(position, focal, up, cfg.azimuth, cfg.elevation)
    if cfg.zoom != 1.0:
        view_angle, parallel_scale = view_angle / cfg.zoom, parallel_scale / cfg.zoom  # vtkCamera.Zoom
    return Camera(
        position=position,
        focal_point=focal,
        view_up=up / np.linalg.norm(up),
        parallel=cfg.projection == "parallel",
        view_angle=view_angle,
        parallel_scale=parallel_scale,
    )


def apply_camera(target: pv.Plotter | pv.Renderer, cam: Camera) -> None:
    """Set a plotter's (or PyVista renderer's) active camera to ``cam``, clipping range reset;
    PyVista then keeps it (``camera_set``) instead of fitting one at the first render."""
    renderer = target.renderer if isinstance(target, pv.Plotter) else target
    vcam = renderer.GetActiveCamera()
    vcam.SetPosition(*cam.position)
    vcam.SetFocalPoint(*cam.focal_point)
    vcam.SetViewUp(*cam.view_up)
    vcam.SetViewAngle(cam.view_angle)
    vcam.SetParallelScale(cam.parallel_scale)
    vcam.SetParallelProjection(cam.parallel)
    renderer.camera_set = True
    renderer.ResetCameraClippingRange()


def _orbit(position: np.ndarray, focal: np.ndarray, up: np.ndarray, azimuth: float, elevation: float):
    """The camera turned about the focal point by VTK's own Azimuth then Elevation (degrees)."""
    camera = vtkCamera()
    camera.SetFocalPoint(*focal)
    camera.SetPosition(*position)
    camera.SetViewUp(*up)
    camera.Azimuth(azimuth)
    camera.Elevation(elevation)
    camera.OrthogonalizeViewUp()
    return np.array(camera.GetPosition()), np.array(camera.GetViewUp())
