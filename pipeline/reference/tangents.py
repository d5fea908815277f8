"""The direction fields the reference knows exactly on a primitive: a model's constant vector
under the object's transform, a plane's texture directions and a cylinder's curvature
directions; any other field on any other source is known only on the mesh (gbuffer.py).
"""
from __future__ import annotations

import numpy as np

from pipeline.config import sources as schema
from pipeline.lighting import get_model
from pipeline.scene.scene import SceneObject
from pipeline.values.rows import unit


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
