"""Float64 references of per-vertex (Gouraud) and per-face (flat) shading on the actual mesh.

The exact-geometry reference (:mod:`pipeline.reference`) says what a surface should look
like; this one says what Gouraud and flat shading of *this tessellation* look
like: the model's NumPy reference evaluated at the mesh's vertices (Gouraud) or at each face's
centroid with its right-handed normal (flat), then interpolated across each triangle with
perspective-correct or screen-space barycentric weights. Rays are cast through the same pixel
centres as :func:`pipeline.reference.rays.camera_rays`. A texture multiplies per pixel, as on
the GPU: each vertex or face is shaded with the material's ``C_d`` and with none, and the pixel
takes ``rest + (full − rest) × texel`` at its interpolated texture coordinates; in a spectral
scene (the texel uplifted, band by band) ``rest + Σ_k (full_k − rest) × texel_k``, ``full_k``
shaded with texel ``e_k``.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from filters import face_normals
from pipeline.lighting import get_model
from pipeline.lighting.facing import flipped, flips_back_faces
from pipeline.lighting.shading_point import ShadingPoint
from pipeline.reference.gbuffer import smooth_mesh
from pipeline.reference.rays import camera_rays
from pipeline.reference.record import shading_point
from pipeline.reference.shade import shade
from pipeline.reference.tangents import exact_tangents
from pipeline.scene.camera import Camera
from pipeline.scene.scene import Scene, SceneObject
from pipeline.detail.inputs import UV_ARRAY
from pipeline.detail.steps import pixel_steps
from pipeline.values.colormap import map_scalars, scalars
from pipeline.values.colors import encode_output

#: Ray-triangle pairs per block of the ray-triangle test: a dozen float64 arrays of this many
#: 3-vectors are alive at once (~300 MB), whatever the mesh's size.
_PAIRS = 1 << 20
#: Slack of the barycentric inside test (float64 rounding on an edge is ~1e-16).
_EDGE = 1e-12


@dataclass
class Raster:
    """Which triangle each pixel sees, and where on it."""

    face: np.ndarray  # (H, W) int, -1 where no triangle
    bary: np.ndarray  # (H, W, 3) perspective-correct barycentric weights (world space)
    bary_screen: np.ndarray  # (H, W, 3) screen-space (noperspective) weights
    front: np.ndarray  # (H, W) bool, the ray meets the face's front (its normal faces the viewer)


def rasterize(points: np.ndarray, triangles: np.ndarray, cam: Camera, width: int, height: int) -> Raster:
    """Ray-cast a triangle mesh (Möller–Trumbore, nearest hit) through every pixel centre."""
    origins, dirs = camera_rays(cam, width, height)
    tri = np.asarray(points, dtype=np.float64)[triangles]
    p0, e1, e2 = tri[:, 0], tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]
    n_rays = len(dirs)
    face = np.full(n_rays, -1)
    bary = np.zeros((n_rays, 3))
    chunk = max(1, _PAIRS // max(len(tri), 1))
    for start in range(0, n_rays, chunk):
        o, d = origins[start:start + chunk, None, :], dirs[start:start + chunk, None, :]
        pvec = np.cross(d, e2)
        det = np.einsum("rtk,tk->rt", pvec, e1)
        with np.errstate(divide="ignore", invalid="ignore"):
            inv = 1.0 / det
            tvec = o - p0
            u = np.einsum("rtk,rtk->rt", tvec, pvec) * inv
            qvec = np.cross(tvec, e1)
            v = np.einsum("rk,rtk->rt", d[:, 0], qvec) * inv
            t = np.einsum("tk,rtk->rt", e2, qvec) * inv
            # a ray through a shared edge or corner must hit a face there, not slip through the
            # crack to one behind: the tests are widened by _EDGE (the nearest hit wins)
            ok = (np.abs(det) > 0) & (u >= -_EDGE) & (v >= -_EDGE) & (u + v <= 1 + _EDGE) & (t > 0)
        t = np.where(ok, t, np.inf)
        best = np.argmin(t, axis=1)
        rows = np.arange(len(best))
        hit = np.isfinite(t[rows, best])
        idx = np.arange(start, start + len(best))
        face[idx[hit]] = best[hit]
        uu, vv = u[rows, best][hit], v[rows, best][hit]
        bary[idx[hit]] = np.stack([1 - uu - vv, uu, vv], axis=1)
    hit = face >= 0
    normals = face_normals(points, triangles)
    front = np.zeros(n_rays, dtype=bool)
    front[hit] = np.einsum("ij,ij->i", normals[face[hit]], -dirs[hit]) > 0
    screen = np.zeros_like(bary)
    screen[hit] = _screen_weights(bary[hit], tri[face[hit]], cam)
    return Raster(face.reshape(height, width), bary.reshape(height, width, 3),
                  screen.reshape(height, width, 3), front.reshape(height, width))


def _screen_weights(bary: np.ndarray, tri: np.ndarray, cam: Camera) -> np.ndarray:
    """Convert perspective-correct weights to screen-space ones: w_i ∝ b_i · depth_i (divided back)."""
    if cam.parallel:
        return bary
    view = cam.view_matrix()
    depth = -(tri @ view[:3, :3].T + view[:3, 3])[..., 2]  # distance along the view axis, per corner
    w = bary * depth
    # a point with perspective-correct weights b has screen weights s_i = b_i z_i / Σ b_j z_j ...
    # inverted: GL interpolates noperspective values with s, perspective ones with b = (s_i/z_i)/Σ(s_j/z_j).
    return w / w.sum(axis=1, keepdims=True)


def _triangles(mesh) -> np.ndarray:
    return mesh.regular_faces if mesh.is_all_triangles else mesh.triangulate().regular_faces


def render_interpolated(scene: Scene, size: tuple[int, int] | None = None) -> tuple[np.ndarray, Raster]:
    """The float64 Gouraud / flat reference image of ``scene`` (objects with other
    interpolations are left as background), and the raster of the first such object."""
    w, h = scene.size(size)
    cam = scene.camera((w, h))
    pixels = np.empty((h, w, 3), dtype=np.uint8)
    pixels[:] = scene.config.render.background.pixel()
    raster = None
    for obj in scene.objects:
        if obj.config.interpolation == "phong":
            continue
        triangles = _triangles(obj.mesh)
        points = np.asarray(obj.mesh.points, dtype=np.float64)
        r = rasterize(points, triangles, cam, w, h)
        raster = raster or r
        colour = _shaded_pixels(scene, obj, points, triangles, r, cam)
        hit = r.face >= 0
        pixels[hit] = encode_output(colour[hit], scene.color_space)
    return pixels, raster


def _face_values(scene: Scene, obj: SceneObject) -> tuple[np.ndarray | None, np.ndarray | None]:
    """A flat object's direction field and colour-by-data scalars per face, taken from its mesh
    made again unexploded (not from the exploded copy the GPU draws): each face's value is the
    mean of its corners' (the field at its centroid; the direction field's length kept, as it
    carries gooch_metal's curvature fade), a cell array's value its own."""
    smooth = smooth_mesh(scene, obj)
    tri = smooth if smooth.is_all_triangles else smooth.triangulate()  # explode_faces's faces, in its order
    corners = tri.regular_faces
    data = tri.point_data
    tangent = np.asarray(data["Tangent"], np.float64)[corners].mean(axis=1) if "Tangent" in data else None
    cmap = obj.color_map
    if cmap is None:
        return tangent, None
    raw = np.asarray(data[cmap.array], np.float64)[corners].mean(axis=1) if cmap.array in data else tri.cell_data[cmap.array]
    return tangent, scalars(raw, cmap.component)


def _shaded_pixels(scene: Scene, obj: SceneObject, points, triangles, r: Raster, cam: Camera) -> np.ndarray:
    """Per-pixel unclamped shaded values from per-vertex or per-face evaluations."""
    two_sided = obj.config.two_sided
    tangent = np.asarray(obj.mesh.point_data["Tangent"], dtype=np.float64) if "Tangent" in obj.mesh.point_data else None
    flat = obj.config.interpolation == "flat"
    if flat:
        p = points[triangles].mean(axis=1)
        n = face_normals(points, triangles)
        tangent, face_scalars = _face_values(scene, obj)
    else:
        p = points
        n = np.asarray(obj.mesh.point_data["Normals"], dtype=np.float64)
        length = np.linalg.norm(n, axis=1, keepdims=True)
        # the shader's sp_unit_normal / sp_checked_normal: a zero normal becomes the view axis
        n = np.where(length > 0, n / np.where(length > 0, length, 1.0), _view_axis(cam))
    v = _view_vectors(p, cam, scene.config.camera.viewer)
    if tangent is None:
        tangent = exact_tangents(obj, p, n)  # a constant vector field, or None when the model reads none
    values = None
    if obj.color_map is not None:  # Gouraud maps at the vertices, flat per face
        values = face_scalars if flat else scalars(np.asarray(obj.mesh.point_data[obj.color_map.array]), obj.color_map.component)
    s = shading_point(obj, scene.color_space, p, n, v, tangent, values)
    texture = obj.inputs.texture
    hit = r.face >= 0
    faces = r.face[hit]
    use_back = flipped(~r.front[hit], two_sided)
    weights = r.bary_screen[hit] if obj.config.interpolation_space == "screen" else r.bary[hit]
    values = _interpolated(scene, obj, s, cam, faces, triangles[faces], use_back, weights)
    if texture is not None:  # the texel multiplies the part that C_d scales, per pixel
        rest = _interpolated(scene, obj, replace(s, Cd=np.zeros_like(s.Cd)), cam, faces, triangles[faces], use_back, weights)
        uv_image = np.full(r.face.shape + (2,), np.nan)
        uv_image[hit] = np.einsum("ik,ikc->ic", weights, np.asarray(obj.mesh.point_data[UV_ARRAY], np.float64)[triangles[faces]])
        dx, dy = pixel_steps(uv_image)
        texel = texture.texel_colors(scene.color_space, uv_image[hit], (dx[hit], dy[hit]))
        if scene.bands is None:
            values = rest + (values - rest) * texel
        else:  # C_d's bands are the texel's uplift times the colour's: shade texels R, G, B, combine linearly
            shades = [_interpolated(scene, obj, replace(s, Cd=np.broadcast_to(e, s.Cd.shape).copy()), cam, faces,
                                    triangles[faces], use_back, weights) for e in np.eye(3)]
            values = rest + sum((full - rest) * texel[:, k:k + 1] for k, full in enumerate(shades))
    out = np.zeros(r.face.shape + (3,))
    if obj.color_map is not None and get_model(obj.config.material.model).lights == "none":
        # unlit has no lighting to interpolate: the scalar is interpolated and mapped per pixel, as on the GPU
        vertex_scalars = scalars(np.asarray(obj.mesh.point_data[obj.color_map.array]), obj.color_map.component)
        weights = r.bary_screen[hit] if obj.config.interpolation_space == "screen" else r.bary[hit]
        per_pixel = np.einsum("ik,ik->i", weights, vertex_scalars[triangles[faces]])
        mapped = map_scalars(obj.color_map, per_pixel, obj.scalar_range, scene.color_space)
        values = shade(scene, obj, ShadingPoint(np.zeros_like(mapped), np.zeros_like(mapped), np.zeros_like(mapped), mapped), cam)
    out[hit] = values
    return out


def _interpolated(scene: Scene, obj: SceneObject, s: ShadingPoint, cam: Camera, faces, corners, use_back, weights) -> np.ndarray:
    """Per-pixel values of ``s`` shaded per face (flat) or per vertex and interpolated with ``weights``.
    A vertex shader has no notion of facing: both sides are shaded where they differ, as on the GPU."""
    front = shade(scene, obj, s, cam)
    back = shade(scene, obj, s.flipped(), cam) if flips_back_faces(obj.config.two_sided) else front
    if obj.config.interpolation == "flat":
        return np.where(use_back[:, None], back[faces], front[faces])
    vf = np.einsum("ik,ikc->ic", weights, front[corners])
    vb = np.einsum("ik,ikc->ic", weights, back[corners])
    return np.where(use_back[:, None], vb, vf)


def _view_axis(cam: Camera) -> np.ndarray:
    """View space's +z (towards the viewer) in world coordinates."""
    return cam.view_matrix()[2, :3]


def _view_vectors(p: np.ndarray, cam: Camera, viewer: str) -> np.ndarray:
    if cam.parallel or viewer == "infinite":
        d = cam.position - cam.focal_point
        return np.broadcast_to(d / np.linalg.norm(d), p.shape).copy()
    d = cam.position - p
    return d / np.linalg.norm(d, axis=1, keepdims=True)
