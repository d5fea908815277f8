"""Write ``ward_steel.binary`` beside this script: isotropic Ward (α = 0.15) tabulated in the
MERL format, the measured material of ``configs/measured_vs_analytic.yaml``.

No MERL file can be downloaded here, so the example tabulates the analytic model it is shown
beside: ``f = (k_d·C_d + k_s·C_s·w)/π`` with shadepipe's Ward ``w`` (SPEC §4), so that
``R = E·π·f·(n·l)`` equals the anisotropic model with ``roughness: [0.15, 0.15]``.
Run: ``python configs/brdfs/tabulate_ward.py`` (about 35 MB; the tests run it when missing).
"""
from pathlib import Path

import numpy as np

from pipeline.values.colors import srgb_to_linear
from pipeline.lighting import MODELS, merl
from pipeline.lighting.surface import LightSample, Surface

OUTPUT = Path(__file__).with_name("ward_steel.binary")
MATERIAL = {"model": "anisotropic", "color": [0.6, 0.62, 0.66], "ambient": 0.0, "diffuse": 0.5, "specular": 0.6,
            "roughness": [0.15, 0.15]}


def ward_brdf(n: np.ndarray, l: np.ndarray, v: np.ndarray) -> np.ndarray:
    model = MODELS["anisotropic"]
    params = model.Params(**MATERIAL)
    t = np.broadcast_to([1.0, 0.0, 0.0], n.shape)  # isotropic: any tangent
    cd = np.broadcast_to(srgb_to_linear(MATERIAL["color"]), n.shape)
    radiance = model.reference_light(params, "linear", Surface(n, np.zeros_like(n), v, Cd=cd, t=t), LightSample(l, np.ones_like(n)))
    return radiance / (np.pi * l[:, 2:3])


def main() -> Path:
    merl.write(OUTPUT, merl.tabulate(ward_brdf))
    return OUTPUT


if __name__ == "__main__":
    print(main())
