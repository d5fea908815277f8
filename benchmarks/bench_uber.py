"""Specialised shaders against one general ("uber") shader: what modelling only what the scene needs buys.

The uber shader is the usual alternative to composing: one fragment program that handles every
light kind (directional; point with falloff none / 1/r / 1/r²; spot) and every term of
lambert, phong and blinn_phong (ambient, diffuse, Phong or Blinn lobe, plastic or metal
highlight), chosen by uniforms, looping over up to :data:`MAX_LIGHTS` lights with an ``int``
count. It is installed exactly as shadepipe installs its composed shaders (the scene's own
``Scene.plotter``, with ``Scene.shader`` returning it; the same surface record, the same
sRGB encoding), so only the lighting code differs. Each scene is drawn both ways and must agree
within one 8-bit level before it is timed:

- steady frame: median over A B A B rounds of one frame each (camera orbiting, so every frame
  really re-renders);
- first frame: building the plotter, compiling, drawing once (Mesa's shader disk cache off,
  so every build compiles), median of A B A B rounds.

    python benchmarks/bench_uber.py [--size 640x480] [--rounds 40] [--first-rounds 5]

Prints a Markdown table for ``benchmarks/RESULTS.md``.
"""
from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import pipeline  # noqa: E402  (selects the off-screen window first)
from _compare import machine  # noqa: E402
from pipeline.lighting.shading_point import shading_point_glsl  # noqa: E402
from pipeline.shaders.compose import NORMAL_GLSL  # noqa: E402
from pipeline.shaders.composed import ComposedShader  # noqa: E402
from pipeline.shaders.snippets import SAFE_POW_GLSL, SRGB_ENCODE_EXTENSION, SRGB_ENCODE_GLSL  # noqa: E402
from pipeline.vtk_side.pixels import window_pixels  # noqa: E402

MAX_LIGHTS = 8
_KIND = {"directional": 0, "point": 1, "spot": 2}
_FALLOFF = {"none": 0, "inverse": 1, "inverse_square": 2}
_LOBE = {"lambert": 0, "phong": 1, "blinn_phong": 2}

# Every light kind and term, chosen by uniforms (dynamically uniform branches). The arithmetic
# is the composed shader's, term by term and in the same order, so the pixels agree.
UBER_GLSL = f"""\
vec3 sp_u_vec(float a[{3 * MAX_LIGHTS}], int i) {{ return vec3(a[3 * i], a[3 * i + 1], a[3 * i + 2]); }}
vec3 sp_uber(sp_ShadingPoint s) {{
  vec3 sp_color = sp_ka * s.Cd * sp_ambient;
  vec3 Cs = sp_u_metal == 1 ? s.Cd : sp_Cs;
  for (int i = 0; i < {MAX_LIGHTS}; ++i) {{
    if (i >= sp_u_count) break;
    int kind = int(sp_u_kind[i]);
    vec3 E = sp_u_vec(sp_u_E, i);
    vec3 l;
    if (kind == 0) {{
      l = sp_u_vec(sp_u_dir, i);
    }} else {{
      vec3 d = sp_u_vec(sp_u_pos, i) - s.p;
      float r = max(length(d), 1.0e-08);
      l = d / r;
      int falloff = int(sp_u_falloff[i]);
      if (falloff == 1) E = E / r;
      else if (falloff == 2) E = E / (r * r);
      if (kind == 2) {{
        float c = dot(-l, sp_u_vec(sp_u_dir, i));
        E = E * (c >= sp_u_cos_cone[i] ? sp_pow(max(c, 0.0), sp_u_exponent[i]) : 0.0);
      }}
    }}
    float nl = dot(s.n, l);
    vec3 term = E * sp_kd * s.Cd * max(nl, 0.0);
    if (sp_u_lobe != 0 && nl > 0.0) {{
      float lobe;
      if (sp_u_lobe == 1) {{
        lobe = dot(2.0 * nl * s.n - l, s.v);
      }} else {{
        vec3 h = l + s.v;
        float len_h = length(h);
        lobe = len_h > 0.0 ? dot(s.n, h) / len_h : 0.0;
      }}
      term = term + E * sp_ks * Cs * sp_pow(lobe, sp_shininess);
    }}
    sp_color += term;
  }}
  return sp_color;
}}
"""


@dataclass(frozen=True)
class UberShader(ComposedShader):
    """The uber program as a ComposedShader, so ShaderBinding installs and updates it; its lights
    go into fixed-size uniform arrays instead of one set of uniforms per light."""

    def view_uniforms(self, view: np.ndarray, parallel: bool, model: np.ndarray | None = None) -> dict:
        pos, direction = [0.0] * (3 * MAX_LIGHTS), [0.0] * (3 * MAX_LIGHTS)
        for i, light in enumerate(self.lights):
            if light.kind == "directional":
                direction[3 * i:3 * i + 3] = -light.in_view(view, direction=light.direction)
            else:
                pos[3 * i:3 * i + 3] = light.in_view(view, point=light.position)
                if light.kind == "spot":
                    direction[3 * i:3 * i + 3] = light.in_view(view, direction=light.direction)
        return {"sp_u_pos": [float(c) for c in pos], "sp_u_dir": [float(c) for c in direction]}


def uber_shader(scene: pipeline.Scene, obj) -> UberShader:
    """The uber shader for ``obj``, filled from the same material and lights as its composed one."""
    composed = scene.shader(obj)
    material, lights = obj.config.material, composed.lights
    if material.model not in _LOBE or obj.config.interpolation != "phong" or scene.color_space != "linear":
        raise ValueError("the uber shader covers lambert / phong / blinn_phong, per fragment, linear colour")
    if len(lights) > MAX_LIGHTS:
        raise ValueError(f"the uber shader loops over at most {MAX_LIGHTS} lights")
    specular = getattr(material, "specular", 0.0)
    pad = lambda values, width=1: [float(c) for c in values] + [0.0] * (width * (MAX_LIGHTS - len(lights)))  # noqa: E731
    uniforms = {
        "sp_Cd": tuple(material.color.values(scene.color_space)), "sp_ka": material.ambient, "sp_kd": material.diffuse,
        "sp_ambient": tuple(float(c) for c in scene.ambient_rgb()),
        "sp_ks": float(specular), "sp_shininess": float(getattr(material, "shininess", 1.0)),
        "sp_Cs": tuple(material.specular_rgb.values(scene.color_space)) if specular else (1.0, 1.0, 1.0),
        "sp_u_metal": int(bool(getattr(material, "metal", False))),
        "sp_u_lobe": _LOBE[material.model] if specular else 0,
        "sp_u_count": len(lights),
        "sp_u_kind": pad(_KIND[light.kind] for light in lights),
        "sp_u_falloff": pad(_FALLOFF[getattr(light, "falloff", "none")] for light in lights),
        "sp_u_E": pad((c for light in lights for c in light.radiance(scene.color_space)), 3),
        "sp_u_cos_cone": pad(float(np.cos(np.radians(getattr(light, "cone_angle", 180.0)))) for light in lights),
        "sp_u_exponent": pad(getattr(light, "exponent", 0.0) for light in lights),
    }
    dec = shading_point_glsl(frozenset({"color"})) + NORMAL_GLSL + SAFE_POW_GLSL + UBER_GLSL + SRGB_ENCODE_GLSL
    # the composed surface record and output, with the uber sum in place of the composed one
    impl = composed.fragment_impl.replace("sp_shade(s)", "sp_uber(s)")
    return UberShader(fragment_dec=dec, fragment_impl=impl, uniforms=uniforms, lights=lights,
                      fragment_extensions=(SRGB_ENCODE_EXTENSION,))


MATERIALS = {
    "lambert": {"model": "lambert", "color": "tan"},
    "phong": {"model": "phong", "color": "tan", "specular": 0.5, "shininess": 24},
    "blinn_phong": {"model": "blinn_phong", "color": "steelblue", "specular": 0.6, "shininess": 40},
    "metal": {"model": "blinn_phong", "color": "gold", "specular": 0.8, "shininess": 60, "metal": True},
}
SCENES = {
    "1 directional, lambert": ("lambert", [{"type": "directional", "direction": [-1, -1, -1]}]),
    "4 lights (2 directional, 2 point 1/r, 1/r²), blinn_phong": ("blinn_phong", [
        {"type": "directional", "direction": [-1, -1, -1], "intensity": 0.5},
        {"type": "directional", "direction": [1, 0.5, -1], "intensity": 0.3},
        {"type": "point", "position": [2, 1, 3], "falloff": "inverse", "intensity": 0.8},
        {"type": "point", "position": [-2, -1, 2], "falloff": "inverse_square", "intensity": 2.0}]),
    "spot + point, phong": ("phong", [
        {"type": "spot", "position": [0, 2, 3], "direction": [0, -2, -3], "cone_angle": 25, "exponent": 4, "intensity": 1.2},
        {"type": "point", "position": [-2, 1, 2], "intensity": 0.5}]),
    "8 lights (mixed kinds), metal blinn_phong": ("metal", [
        {"type": "directional", "direction": [-1, -1, -1], "intensity": 0.3},
        {"type": "directional", "direction": [1, -1, -1], "intensity": 0.2},
        {"type": "point", "position": [2, 1, 3], "intensity": 0.3},
        {"type": "point", "position": [-2, 1, 3], "falloff": "inverse", "intensity": 0.5},
        {"type": "point", "position": [0, -2, 3], "falloff": "inverse_square", "intensity": 1.0},
        {"type": "spot", "position": [0, 2, 3], "direction": [0, -2, -3], "cone_angle": 20, "intensity": 0.4},
        {"type": "spot", "position": [2, 2, 2], "direction": [-1, -1, -1], "cone_angle": 30, "exponent": 2,
         "falloff": "inverse", "intensity": 0.6},
        {"type": "directional", "direction": [0, 1, -1], "intensity": 0.1}]),
}


def scene_dict(material: str, lights: list[dict], size) -> dict:
    return {
        "render": {"size": list(size), "background": "black"},
        "camera": {"position": [0, 0, 4], "focal_point": [0, 0, 0]},
        "ambient": {"intensity": 0.1},
        "lights": lights,
        "objects": [{"source": {"primitive": "sphere", "radius": 1, "resolution": 128}, "material": MATERIALS[material]}],
    }


def build(spec: dict, uber: bool):
    """The scene's plotter, rendered once, with its composed shaders or the uber shader; the build time (s)."""
    start = time.perf_counter()
    scene = pipeline.load(spec)
    if uber:  # composed first (uber_shader reads them), then Scene.plotter installs these instead
        shaders = {obj.index: uber_shader(scene, obj) for obj in scene.objects}
        scene.shader = lambda obj: shaders[obj.index]
    pl = scene.plotter()
    return pl, time.perf_counter() - start


def frame(pl) -> float:
    pl.camera.Azimuth(3.0)
    start = time.perf_counter()
    pl.ren_win.Render()
    pl.ren_win.WaitForCompletion()
    return time.perf_counter() - start


def run(name: str, spec: dict, rounds: int, first_rounds: int) -> dict:
    composed, _ = build(spec, uber=False)
    uber, _ = build(spec, uber=True)
    try:
        a, b = window_pixels(composed.ren_win).astype(int), window_pixels(uber.ren_win).astype(int)
        diff = int(np.abs(a - b).max())
        if diff > 1:
            raise SystemExit(f"{name}: the uber shader's pixels differ from the composed ones by {diff} levels: not a fair race")
        lit = int((a.max(axis=2) > 0).sum())
        for pl in (composed, uber):
            frame(pl)  # warm-up
        steady_a, steady_b = [], []
        for _ in range(rounds):
            steady_a.append(frame(composed))
            steady_b.append(frame(uber))
    finally:
        composed.close()
        uber.close()
    first_a, first_b = [], []
    for _ in range(first_rounds):
        for uber_side, times in ((False, first_a), (True, first_b)):
            pl, seconds = build(spec, uber_side)
            pl.close()
            times.append(seconds)
    med = statistics.median
    ratios = sorted(x / y for x, y in zip(steady_b, steady_a))
    return {"name": name, "diff": diff, "lit": lit, "a_ms": med(steady_a) * 1e3, "b_ms": med(steady_b) * 1e3,
            "speedup": med(steady_b) / med(steady_a), "q1": statistics.quantiles(ratios, n=4)[0],
            "q3": statistics.quantiles(ratios, n=4)[2], "first_a_ms": med(first_a) * 1e3, "first_b_ms": med(first_b) * 1e3}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", default="640x480")
    ap.add_argument("--rounds", type=int, default=40, help="A B rounds of steady frames")
    ap.add_argument("--first-rounds", type=int, default=5, help="A B rounds of first frames")
    args = ap.parse_args()
    os.environ["MESA_SHADER_CACHE_DISABLE"] = "true"  # read when the first GL context opens: every build compiles
    size = tuple(int(v) for v in args.size.split("x"))
    rows = []
    for name, (material, lights) in SCENES.items():
        row = run(name, scene_dict(material, lights, size), args.rounds, args.first_rounds)
        rows.append(row)
        print(row, file=sys.stderr, flush=True)
    lines = [f"{machine()}; {size[0]}x{size[1]}, a 128-segment sphere; `python benchmarks/bench_uber.py "
             f"--size {args.size} --rounds {args.rounds} --first-rounds {args.first_rounds}`.", "",
             "| scene | max pixel diff | composed frame ms | uber frame ms | speed-up (uber / composed) | middle half of per-round ratios "
             "| composed first frame ms | uber first frame ms |",
             "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(f"| {r['name']} | {r['diff']} | {r['a_ms']:.1f} | {r['b_ms']:.1f} | {r['speedup']:.2f}× | "
                     f"{r['q1']:.2f}–{r['q3']:.2f} | {r['first_a_ms']:.0f} | {r['first_b_ms']:.0f} |")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
