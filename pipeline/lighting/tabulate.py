"""An analytic material tabulated in the MERL format, for ``measured: {tabulate: ...}``.

The table holds ``f = R / (π · E · (n·l))`` of the material's own float64 reference at the
centre of every bin (:func:`pipeline.lighting.merl.tabulate`), in linear RGB, so that the
measured model renders the material as the binning sees it: rendered beside the material
itself, the difference is what the MERL binning costs. MERL tables are isotropic, so only
materials whose lobe is (lambert, phong, blinn_phong, anisotropic with equal roughnesses) and
whose colour is one colour (not a colormap) can be tabulated.
"""
from __future__ import annotations

from functools import lru_cache
from typing import Annotated, Union

import numpy as np
from pydantic import AfterValidator, Field

from pipeline.lighting import merl
from pipeline.lighting.anisotropic import Anisotropic, AnisotropicParams
from pipeline.lighting.blinn_phong import BlinnPhong, BlinnPhongParams
from pipeline.lighting.lambert import Lambert, LambertParams
from pipeline.lighting.phong import Phong, PhongParams
from pipeline.lighting.evaluate import evaluate, surface_record
from pipeline.lighting.shading_point import LightSample
from pipeline.values.colors import Color

#: The models whose materials can be tabulated, by name.
TABULATED = {m.name: m for m in (Lambert(), Phong(), BlinnPhong(), Anisotropic())}


def _isotropic(params):
    if not isinstance(params.color, Color):
        raise ValueError("a tabulated material needs one colour, not a colormap")
    if isinstance(params, AnisotropicParams) and params.roughness[0] != params.roughness[1]:
        raise ValueError(f"MERL tables are isotropic: roughness must be [α, α], got {list(params.roughness)}")
    return params


#: A material that ``measured`` may tabulate instead of reading a file.
TabulatedMaterial = Annotated[
    Union[LambertParams, PhongParams, BlinnPhongParams, AnisotropicParams], Field(discriminator="model"),
    AfterValidator(_isotropic),
]


@lru_cache(maxsize=4)
def tabulated(params) -> np.ndarray:
    """The ``(90, 90, 180, 3)`` MERL table of ``params`` (about a second: 1.46M evaluations), read-only."""
    model = TABULATED[params.model]
    cd = params.color.values("linear")

    def brdf(n: np.ndarray, l: np.ndarray, v: np.ndarray) -> np.ndarray:
        t = np.broadcast_to([1.0, 0.0, 0.0], n.shape)  # isotropic: any tangent serves
        s = surface_record(model, params, n, np.zeros_like(n), v, np.broadcast_to(cd, n.shape), t)
        radiance = evaluate(model, params, s, [LightSample(l, np.ones_like(n))], "linear", np.zeros(3))  # no ambient
        cosine = np.pi * l[:, 2:3]
        return np.divide(radiance, cosine, out=np.zeros_like(radiance), where=cosine > 0)

    table = merl.tabulate(brdf)
    table.setflags(write=False)
    return table
