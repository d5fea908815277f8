"""The GLSL of fluorescence (docs/README.md#fluorescence): ``vec3 sp_fluoresce(sp_ShadingPoint s)``, what the surface
re-radiates from every light handed to it, diffusely (``k_d · max(n·l, 0)``, as the diffuse term).

A light's band values are one fixed spectrum ``Ê`` (intensity × colour, the ``sp_L<i>_E`` of every
band group) times what its sample adds at the point (``att · spot``, docs/lights.md). So the sum over
the bands in, ``Σ_bi D(bo, bi) · Ê(bi)``, is the same at every point: it is summed here, once per
light (``F = k_d · D · Ê``, a ``const`` array by out group), and the shader scales it by the
light's ``att · spot · max(n·l, 0)`` at the point: ``L.E`` read in the band where ``Ê`` is
largest (``sp_g`` set to that band's group while the light is sampled), divided by ``Ê`` there.
Measured: the same pixels as summing 3×3 blocks over the in groups in the shader, at a
fraction of the cost (benchmarks/RESULTS.md).

- Spectral: inside the band loop, for the band group being shaded (``sp_g``, the out bands).
- RGB: the reduced 3×3 matrix times the lights' summed diffuse irradiance.
"""
from __future__ import annotations

import numpy as np

from pipeline.shaders.bands import glsl_mat3, glsl_vec3
from pipeline.shaders.snippets import glsl_float
from pipeline.lighting.fluorescence import band_matrix, reduced
from pipeline.values.spectra import Bands


def _spectral(material, lights, bands: Bands) -> str:
    d = material.diffuse * band_matrix(material.fluorescence, bands)
    groups = len(bands.groups)
    decls, body = "", "  int g_out = sp_g;\n  vec3 f = vec3(0.0);\n"
    for i, light in enumerate(lights):
        e_hat = np.concatenate([np.asarray(light.radiance(g)) for g in bands.groups])[:bands.n]
        k = int(np.argmax(np.abs(e_hat)))
        if e_hat[k] == 0:
            continue  # a light of intensity 0 re-radiates nothing
        f = np.zeros(3 * groups)
        f[:bands.n] = d @ e_hat
        decls += f"const vec3 sp_fl_F{i}[{groups}] = vec3[{groups}]({', '.join(glsl_vec3(f[3 * g:3 * g + 3]) for g in range(groups))});\n"
        body += (f"  sp_g = {k // 3};\n  {{ sp_LightSample L = sp_sample_{i}(s.p); "
                 f"f += sp_fl_F{i}[g_out] * (L.E[{k % 3}] / {glsl_float(e_hat[k])} * max(dot(s.n, L.l), 0.0)); }}\n")
    return decls + "vec3 sp_fluoresce(sp_ShadingPoint s) {\n" + body + "  sp_g = g_out;\n  return f;\n}\n"


def fluorescence_glsl(material, lights, spectral: Bands | None) -> str:
    """``sp_fluoresce`` for ``material.fluorescence`` lit by ``lights`` (the light samples ``sp_sample_<i>``)."""
    if spectral is not None:
        return _spectral(material, lights, spectral)
    m = material.diffuse * reduced(material.fluorescence)
    samples = "".join(f"  {{ sp_LightSample L = sp_sample_{i}(s.p); e += L.E * max(dot(s.n, L.l), 0.0); }}\n"
                      for i in range(len(lights)))
    return (f"const mat3 sp_fl_M = {glsl_mat3(m)};  // the reduced re-radiation matrix ({material.fluorescence.reduction}), × k_d\n"
            "vec3 sp_fluoresce(sp_ShadingPoint s) {\n  vec3 e = vec3(0.0);\n" + samples + "  return sp_fl_M * e;\n}\n")


def has_fluorescence(material) -> bool:
    return getattr(material, "fluorescence", None) is not None
