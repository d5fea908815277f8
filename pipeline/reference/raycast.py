"""Float64 reference renderer: ray-cast analytic primitives, shade with the models' NumPy references.

Exact geometry and exact normals, the same camera rays as VTK's (pixel centres, vertical view
angle), the same conventions (SPEC §2, §4). It renders what a finely tessellated GPU image
converges to, so the two can be compared per pixel (CIEDE2000, :func:`delta_e`).
Exact sources: every primitive (sphere, cube, plane, cylinder, cone, torus) under any object
transform; every other object is shaded from float G-buffers of its own mesh (gbuffer.py).
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from pipeline.scene.camera import Camera
from pipeline.values.colormap import map_scalars, scalars
from pipeline.values.colors import colour_science, encode_output
from pipeline.config import schema
from pipeline.lighting import get_model
from pipeline.lighting.surface import Surface, unit
from pipeline.reference.gbuffer import render_gbuffer
from pipeline.shaders.compose import handed_lights
from pipeline.scene.scene import Scene, SceneObject

#: Sources the ray-caster intersects exactly.
PRIMITIVES = (schema.Sphere, schema.Cube, schema.Plane, schema.Cylinder, schema.Cone, schema.Torus)
#: Filters after which a primitive's mesh is no longer that primitive's surface (moved or cut).
SHAPE_FILTERS = ("contour", "threshold", "smooth")

#: Intersections closer than this (relative to the ray parameter scale) are ignored.
_T_MIN = 1e-9
#: Intersections farther than this are misses (far beyond any coordinate a scene may hold, 1e15).
_T_FAR = 1e30


@dataclass
class ReferenceImage:
    """A reference render: 8-bit pixels, the unclamped shaded values, and which pixels hit what."""

    pixels: np.ndarray  # (H, W, 3) uint8, as the GPU image is stored
    shaded: np.ndarray  # (H, W, 3) float64, before clamping and encoding (NaN on background)
    object_index: np.ndarray  # (H, W) int, -1 for background
    points: np.ndarray  # (H, W, 3) world-space hit points (NaN on background)
    methods: list[str]  # per object: "exact" (ray-cast primitive) or "gbuffer" (its mesh, see gbuffer.py)


def camera_rays(cam: Camera, width: int, height: int) -> tuple[np.ndarray, np.ndarray]:
    """World-space ray origins and unit directions through pixel centres, row 0 at the top."""
    view = cam.view_matrix()
    x_axis, y_axis, z_axis = view[0, :3], view[1, :3], view[2, :3]
    aspect = width / height
    ndc_x = (2.0 * (np.arange(width) + 0.5) / width) - 1.0
    ndc_y = 1.0 - (2.0 * (np.arange(height) + 0.5) / height)
    gx, gy = np.meshgrid(ndc_x, ndc_y)
    gx, gy = gx.reshape(-1, 1), gy.reshape(-1, 1)
    if cam.parallel:
        s = cam.parallel_scale
        origins = cam.position + gx * s * aspect * x_axis + gy * s * y_axis
        dirs = np.broadcast_to(-z_axis, origins.shape).copy()
    else:
        t = np.tan(np.radians(cam.view_angle) / 2)
        dirs = -z_axis + gx * t * aspect * x_axis + gy * t * y_axis
        dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
        origins = np.broadcast_to(cam.position, dirs.shape).copy()
    return origins, dirs


def project_points(cam: Camera, width: int, height: int, points: np.ndarray) -> np.ndarray:
    """Pixel coordinates ``(column, row)`` of world points, row 0 at the top (inverse of :func:`camera_rays`)."""
    view = cam.view_matrix()
    q = np.asarray(points, dtype=np.float64) @ view[:3, :3].T + view[:3, 3]
    aspect = width / height
    if cam.parallel:
        ndc_x, ndc_y = q[:, 0] / (cam.parallel_scale * aspect), q[:, 1] / cam.parallel_scale
    else:
        t = np.tan(np.radians(cam.view_angle) / 2)
        ndc_x, ndc_y = q[:, 0] / (-q[:, 2] * t * aspect), q[:, 1] / (-q[:, 2] * t)
    return np.stack([(ndc_x + 1) * width / 2 - 0.5, (1 - ndc_y) * height / 2 - 0.5], axis=1)


def intersect(obj: SceneObject, origins: np.ndarray, dirs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Ray parameter ``t`` (inf where missed) and world normals of one object's exact surface."""
    inv = np.linalg.inv(obj.matrix)
    o = origins @ inv[:3, :3].T + inv[:3, 3]
    d = dirs @ inv[:3, :3].T  # not renormalised: t stays the world-space ray parameter
    src = obj.config.source
    if isinstance(src, schema.Sphere):
        t, n_obj = _sphere(o, d, src.radius)
    elif isinstance(src, schema.Cube):
        t, n_obj = _box(o, d, src.size / 2)
    elif isinstance(src, schema.Plane):
        t, n_obj = _plane(o, d, src.size / 2)
    elif isinstance(src, schema.Cylinder):
        t, n_obj = _cylinder(o, d, src)
    elif isinstance(src, schema.Cone):
        t, n_obj = _cone(o, d, src)
    elif isinstance(src, schema.Torus):
        t, n_obj = _torus(o, d, src.ring_radius, src.cross_section_radius)
    else:
        raise NotImplementedError(f"the reference renderer has no exact {type(src).__name__.lower()}")
    n = n_obj @ inv[:3, :3]  # inverse transpose: n_world = M^-T n_obj
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
    return t, n


def _sphere(o, d, radius):
    a = np.einsum("ij,ij->i", d, d)
    b = np.einsum("ij,ij->i", o, d)
    c = np.einsum("ij,ij->i", o, o) - radius * radius
    disc = b * b - a * c
    hit = disc >= 0
    sq = np.sqrt(np.where(hit, disc, 0.0))
    t0, t1 = (-b - sq) / a, (-b + sq) / a
    t = np.where(t0 > _T_MIN, t0, np.where(t1 > _T_MIN, t1, np.inf))
    t = np.where(hit, t, np.inf)
    p = o + np.where(np.isfinite(t), t, 0.0)[:, None] * d
    return t, p / radius


def _box(o, d, half):
    with np.errstate(divide="ignore", invalid="ignore"):
        inv_d = 1.0 / d
        t_lo, t_hi = (-half - o) * inv_d, (half - o) * inv_d
    t_near = np.nanmax(np.minimum(t_lo, t_hi), axis=1)
    t_far = np.nanmin(np.maximum(t_lo, t_hi), axis=1)
    hit = (t_near <= t_far) & (t_far > _T_MIN)
    t = np.where(hit, np.where(t_near > _T_MIN, t_near, t_far), np.inf)
    p = o + np.where(np.isfinite(t), t, 0.0)[:, None] * d
    axis = np.argmax(np.abs(p) / half, axis=1)
    n = np.zeros_like(p)
    n[np.arange(len(p)), axis] = np.sign(p[np.arange(len(p)), axis])
    return t, n


def _cylinder(o, d, src):
    """PyVista's cylinder: axis ``direction`` through the origin, ``height`` long, caps if ``capping``."""
    axis = np.asarray(src.direction, dtype=np.float64) / np.linalg.norm(src.direction)
    half = src.height / 2
    oa, da = o @ axis, d @ axis
    o_r, d_r = o - oa[:, None] * axis, d - da[:, None] * axis
    a = np.einsum("ij,ij->i", d_r, d_r)
    b = np.einsum("ij,ij->i", o_r, d_r)
    c = np.einsum("ij,ij->i", o_r, o_r) - src.radius**2
    disc = b * b - a * c
    with np.errstate(divide="ignore", invalid="ignore"):
        sq = np.sqrt(np.where(disc >= 0, disc, 0.0))
        candidates = [(-b - sq) / a, (-b + sq) / a]
        sides = [np.where((disc >= 0) & (a > 0) & (np.abs(oa + t * da) <= half) & (t > _T_MIN), t, np.inf) for t in candidates]
        caps = []
        if src.capping:
            for h in (-half, half):
                t = (h - oa) / da
                q = o_r + np.where(np.isfinite(t), t, 0.0)[:, None] * d_r
                caps.append(np.where((np.einsum("ij,ij->i", q, q) <= src.radius**2) & (t > _T_MIN), t, np.inf))
    hits = np.stack(sides + caps, axis=1)
    which = np.argmin(hits, axis=1)
    t = hits[np.arange(len(hits)), which]
    p = o + np.where(np.isfinite(t), t, 0.0)[:, None] * d
    radial = p - (p @ axis)[:, None] * axis
    n = np.where((which < 2)[:, None], radial / np.maximum(np.linalg.norm(radial, axis=1, keepdims=True), 1e-300),
                 np.sign(p @ axis)[:, None] * axis)
    return t, n


def _cone(o, d, src):
    """PyVista's cone: apex at +height/2 along ``direction``, base disk of ``radius`` at −height/2."""
    axis = np.asarray(src.direction, dtype=np.float64) / np.linalg.norm(src.direction)
    half, k2 = src.height / 2, (src.radius / src.height) ** 2
    oa, da = o @ axis, d @ axis
    o_r, d_r = o - oa[:, None] * axis, d - da[:, None] * axis
    # |radial|² = k²(h/2 − s)² along the ray: a quadratic in t
    a = np.einsum("ij,ij->i", d_r, d_r) - k2 * da * da
    b = np.einsum("ij,ij->i", o_r, d_r) + k2 * (half - oa) * da
    c = np.einsum("ij,ij->i", o_r, o_r) - k2 * (half - oa) ** 2
    disc = b * b - a * c
    with np.errstate(divide="ignore", invalid="ignore"):
        sq = np.sqrt(np.where(disc >= 0, disc, 0.0))
        candidates = [(-b - sq) / a, (-b + sq) / a]
        # a ray along the side (a ≈ 0) has a root far away: nothing the scene's coordinates can reach
        sides = [np.where((disc >= 0) & (np.abs(oa + t * da) <= half) & (t > _T_MIN) & (t < _T_FAR), t, np.inf)
                 for t in candidates]
        caps = []
        if src.capping:
            t = (-half - oa) / da
            q = o_r + np.where(np.isfinite(t), t, 0.0)[:, None] * d_r
            caps.append(np.where((np.einsum("ij,ij->i", q, q) <= src.radius**2) & (t > _T_MIN), t, np.inf))
    hits = np.stack(sides + caps, axis=1)
    hits[np.isnan(hits)] = np.inf
    which = np.argmin(hits, axis=1)
    t = hits[np.arange(len(hits)), which]
    p = o + np.where(np.isfinite(t), t, 0.0)[:, None] * d
    s_axis = p @ axis
    radial = p - s_axis[:, None] * axis
    side_normal = radial + (k2 * (half - s_axis))[:, None] * axis  # the gradient of |radial|² − k²(h/2 − s)², halved
    n = np.where((which < 2)[:, None], side_normal, -axis)
    return t, n


def _torus(o, d, ring, tube):
    """PyVista's parametric torus about z: ``(|p|² + R² − r²)² = 4R²(x² + y²)``, a quartic in t
    solved by the eigenvalues of its companion matrix, then polished by Newton steps in float64."""
    a = np.einsum("ij,ij->i", d, d)
    b = 2 * np.einsum("ij,ij->i", o, d)
    c = np.einsum("ij,ij->i", o, o) + ring**2 - tube**2
    dxy = d[:, 0] ** 2 + d[:, 1] ** 2
    odxy = o[:, 0] * d[:, 0] + o[:, 1] * d[:, 1]
    oxy = o[:, 0] ** 2 + o[:, 1] ** 2
    coeffs = np.stack([a * a, 2 * a * b, b * b + 2 * a * c - 4 * ring**2 * dxy, 2 * b * c - 8 * ring**2 * odxy,
                       c * c - 4 * ring**2 * oxy], axis=1)
    monic = coeffs[:, 1:] / coeffs[:, :1]
    companion = np.zeros((len(o), 4, 4))
    companion[:, 0, :] = -monic
    companion[:, 1, 0] = companion[:, 2, 1] = companion[:, 3, 2] = 1.0
    with np.errstate(all="ignore"):  # rays far from the torus have roots far away: inf is a miss
        roots = np.linalg.eigvals(companion)
        real = np.abs(roots.imag) <= 1e-6 * (1.0 + np.abs(roots.real))
        t = roots.real.copy()
        for _ in range(3):  # Newton on the quartic itself
            value = (((coeffs[:, :1] * t + coeffs[:, 1:2]) * t + coeffs[:, 2:3]) * t + coeffs[:, 3:4]) * t + coeffs[:, 4:5]
            slope = ((4 * coeffs[:, :1] * t + 3 * coeffs[:, 1:2]) * t + 2 * coeffs[:, 2:3]) * t + coeffs[:, 3:4]
            t = np.where(slope != 0, t - value / slope, t)
        # a root is a hit only where the point is on the torus (Newton may wander off a spurious one)
        q = o[:, None, :] + t[..., None] * d[:, None, :]
        size = np.einsum("ijk,ijk->ij", q, q)
        residual = (size + ring**2 - tube**2) ** 2 - 4 * ring**2 * (q[..., 0] ** 2 + q[..., 1] ** 2)
        on = np.abs(residual) <= 1e-9 * (size + ring**2 + tube**2) ** 2
    t = np.where(real & on & (t > _T_MIN) & np.isfinite(t), t, np.inf).min(axis=1)
    p = o + np.where(np.isfinite(t), t, 0.0)[:, None] * d
    squared = np.einsum("ij,ij->i", p, p) + ring**2 - tube**2
    n = 4 * squared[:, None] * p
    n[:, :2] -= 8 * ring**2 * p[:, :2]
    return t, n


def exact_tangents(obj: SceneObject, p: np.ndarray, n: np.ndarray) -> np.ndarray | None:
    """The exact direction field of ``obj``'s model at world points ``p`` with normals ``n``, or
    None when the model reads none. Curvature directions are known exactly on a cylinder's
    side (minimum: the axis, oriented as :func:`filters.curvature.orient` does; maximum:
    ``min × n``), texture directions on a plane (``u`` along its x, ``v`` along its y)."""
    params = obj.config.material
    model = get_model(params.model)
    if "tangent" not in model.needs(params):
        return None
    field = model.tangent(params)
    linear = obj.matrix[:3, :3]
    src = obj.config.source
    if field.kind == "vector":
        return np.broadcast_to(unit((linear @ np.asarray(field.vector))[None]), p.shape).copy()
    if field.kind in ("u", "v") and isinstance(src, schema.Plane):
        return np.broadcast_to(unit((linear @ np.eye(3)[0 if field.kind == "u" else 1])[None]), p.shape).copy()
    if field.kind.startswith("curvature") and isinstance(src, schema.Cylinder):
        axis = unit((linear @ np.asarray(src.direction))[None])[0]
        axis *= np.sign(axis[np.argmax(np.abs(axis))])
        minimum = np.broadcast_to(axis, p.shape)
        return minimum.copy() if field.kind == "curvature_min" else np.cross(minimum, n)
    raise NotImplementedError(f"the reference renderer has no exact {field.kind} field on a {type(src).__name__.lower()}")


def _plane(o, d, half):
    with np.errstate(divide="ignore", invalid="ignore"):
        t = -o[:, 2] / d[:, 2]
    p = o + np.where(np.isfinite(t), t, 0.0)[:, None] * d
    inside = (np.abs(p[:, 0]) <= half) & (np.abs(p[:, 1]) <= half) & (t > _T_MIN)
    n = np.zeros_like(p)
    n[:, 2] = 1.0
    return np.where(inside, t, np.inf), n


def surface(obj: SceneObject, color_space: str, p: np.ndarray, n: np.ndarray, v: np.ndarray,
            t: np.ndarray | None = None, scalars: np.ndarray | None = None) -> Surface:
    """The surface record of ``obj`` at world points ``p``: normals ``n``, viewer directions ``v``,
    the direction field ``t`` (when its model needs one) and ``C_d``, as the shader fills it.
    A colormap's ``scalars`` at the points are interpolated on the object's mesh when not given."""
    params = obj.config.material
    model = get_model(params.model)
    needs = model.needs(params)
    cd = None
    if obj.color_map is not None:
        values = scalars_on_mesh(obj, p) if scalars is None else scalars
        cd = map_scalars(obj.color_map, values, obj.scalar_range, color_space)
    elif "color" in needs:
        cd = np.broadcast_to(model.diffuse_color(params).values(color_space), p.shape).copy()
    return Surface(n, p, v, Cd=cd, t=unit(t) if t is not None and "tangent" in needs else None)


def scalars_on_mesh(obj: SceneObject, p: np.ndarray) -> np.ndarray:
    """The colormap's scalar at points ``p`` near ``obj``'s surface: its point array interpolated
    (barycentric) at the closest point of the closest triangle, or its cell array's value there."""
    cmap = obj.color_map
    mesh = obj.mesh
    cells, closest = mesh.find_closest_cell(p, return_closest_point=True)
    if cmap.array not in mesh.point_data:
        return scalars(np.asarray(mesh.cell_data[cmap.array])[cells], cmap.component)
    tri = mesh.regular_faces[cells]
    corners = np.asarray(mesh.points, dtype=np.float64)[tri]
    e1, e2, q = corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0], closest - corners[:, 0]
    d11, d12, d22 = (e1 * e1).sum(1), (e1 * e2).sum(1), (e2 * e2).sum(1)
    q1, q2 = (q * e1).sum(1), (q * e2).sum(1)
    det = np.where(d11 * d22 - d12 * d12 != 0, d11 * d22 - d12 * d12, 1.0)
    b1, b2 = (d22 * q1 - d12 * q2) / det, (d11 * q2 - d12 * q1) / det
    weights = np.stack([1 - b1 - b2, b1, b2], axis=1)
    values = scalars(np.asarray(mesh.point_data[cmap.array]), cmap.component)[tri]
    return (weights * values).sum(axis=1)


def shade(scene: Scene, obj: SceneObject, s: Surface, cam: Camera) -> np.ndarray:
    """Float64 shaded values of ``obj`` at the surface points ``s``: the model's base plus its
    light term for each light handed to it, exactly the composed shader's sum. A spectral
    scene is shaded band group by band group (``s.Cd`` in linear RGB is then each group's
    uplift for a colormap, the material colour's bands otherwise) and summed into linear sRGB."""
    bands = scene.bands
    if bands is None:
        return _shade_in(scene, obj, s, cam, scene.color_space)
    total = np.zeros_like(s.n)
    for group in bands.groups:
        cd = None if s.Cd is None else _group_color(obj, s.Cd, group)
        values = _shade_in(scene, obj, replace(s, Cd=cd), cam, group)
        total += values @ group.to_srgb.T
    return total


def _group_color(obj: SceneObject, rgb: np.ndarray, group) -> np.ndarray:
    if obj.color_map is not None:
        return group.uplift(rgb)
    params = obj.config.material
    return np.broadcast_to(get_model(params.model).diffuse_color(params).values(group), rgb.shape).copy()


def _shade_in(scene: Scene, obj: SceneObject, s: Surface, cam: Camera, cs) -> np.ndarray:
    """:func:`shade` in one colour space or spectral band group ``cs``."""
    params = obj.config.material
    model = get_model(params.model)
    ambient = scene.ambient_rgb(cs)
    result = model.reference_base(params, cs, ambient, s)  # zero where the model has no base
    camera_to_world = np.linalg.inv(cam.view_matrix())
    for light in handed_lights(model, obj.lights):
        result = result + model.reference_light(params, cs, s, light.sample(s.p, cs, camera_to_world))
    return np.broadcast_to(result, s.n.shape).copy()


def has_exact(obj: SceneObject) -> bool:
    """Whether ``obj`` is a primitive, not reshaped by its filters, whose surface and direction
    field the ray-caster knows exactly."""
    if not isinstance(obj.config.source, PRIMITIVES) or any(step.name in SHAPE_FILTERS for step in obj.config.filters):
        return False
    try:
        exact_tangents(obj, np.zeros((1, 3)), np.array([[0.0, 0.0, 1.0]]))
    except NotImplementedError:
        return False
    return True


def render_reference(scene: Scene, size: tuple[int, int] | None = None, viewer: str | None = None) -> ReferenceImage:
    """Render ``scene`` in float64 at ``size`` (default: the scene's), with the scene's viewer
    model unless ``viewer`` says otherwise (``local`` is the truth an infinite viewer approximates).

    Primitives are ray-cast exactly; other objects (mesh files, data sets, a direction field
    known only on the mesh) come from float G-buffers of their meshes
    (:mod:`pipeline.reference.gbuffer`); the nearer surface along each ray wins."""
    viewer = viewer or scene.config.camera.viewer
    w, h = scene.size(size)
    cam = scene.camera((w, h))
    origins, dirs = camera_rays(cam, w, h)
    methods = ["exact" if has_exact(obj) else "gbuffer" for obj in scene.objects]
    buffered = [obj for obj, m in zip(scene.objects, methods) if m == "gbuffer"]
    gb = render_gbuffer(scene, buffered, (w, h)) if buffered else None
    best_t = np.full(len(dirs), np.inf)
    best_obj = np.full(len(dirs), -1)
    normals = np.zeros_like(dirs)
    for k, obj in enumerate(scene.objects):
        if methods[k] == "exact":
            t, n = intersect(obj, origins, dirs)
        else:
            on = gb.object_index.reshape(-1) == obj.index
            points = gb.points.reshape(-1, 3)
            t = np.where(on, np.einsum("ij,ij->i", np.where(on[:, None], points, 0.0) - origins, dirs), np.inf)
            n = gb.normals.reshape(-1, 3)
        closer = t < best_t
        best_t[closer], best_obj[closer], normals[closer] = t[closer], k, n[closer]
    shaded = np.full_like(dirs, np.nan)
    points = np.full_like(dirs, np.nan)
    for k, obj in enumerate(scene.objects):
        sel = best_obj == k
        if not sel.any():
            continue
        tangents, values = None, None
        if methods[k] == "exact":
            p = origins[sel] + best_t[sel, None] * dirs[sel]
        else:
            p = gb.points.reshape(-1, 3)[sel]
            tangents = None if gb.tangents is None else gb.tangents.reshape(-1, 3)[sel]
            values = None if gb.scalars is None else gb.scalars.reshape(-1)[sel]
        points[sel] = p
        v = -dirs[sel] if viewer == "local" else np.broadcast_to(cam.view_matrix()[2, :3], p.shape).copy()
        n = normals[sel]
        if obj.config.two_sided:
            n = np.where(np.einsum("ij,ij->i", n, v)[:, None] < 0, -n, n)
        if methods[k] == "exact" or "Tangent" not in obj.mesh.point_data:  # a constant vector field, or none
            tangents = exact_tangents(obj, p, n)
        shaded[sel] = shade(scene, obj, surface(obj, scene.color_space, p, n, v, tangents, values), cam)
    pixels = np.empty((len(dirs), 3), dtype=np.uint8)
    pixels[:] = scene.config.render.background.pixel()
    hit = best_obj >= 0
    pixels[hit] = encode_output(shaded[hit], scene.color_space)
    return ReferenceImage(pixels.reshape(h, w, 3), shaded.reshape(h, w, 3), best_obj.reshape(h, w),
                          points.reshape(h, w, 3), methods)


def delta_e(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Per-pixel CIEDE2000 between two 8-bit sRGB images (colour-science)."""
    colour = colour_science()
    lab = [colour.XYZ_to_Lab(colour.sRGB_to_XYZ(np.asarray(x, dtype=np.float64) / 255.0)) for x in (a, b)]
    return colour.delta_E(lab[0], lab[1], method="CIE 2000")
