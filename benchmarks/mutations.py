"""Apply small deliberate mistakes to a copy of the tree, one at a time, and report which
tests catch each (every listed mutation must be caught).

Each mutation is a (file, text, replacement, what it breaks) in the spirit of a reviewer's
"a 2 % error in k_d would pass": coefficients off by 2 %, a colour decoded wrongly, a vector
transformed by the wrong matrix. The copy is made with ``git worktree`` (committed code
only); the accuracy tests run there with ``PYTHONPATH`` pointing at it.

Run: ``python3 benchmarks/mutations.py [--tests tests/test_hand_values.py ...] [--match TEXT]`` (about a
minute a mutation).
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

MUTATIONS = [
    ("pipeline/lighting/lambert.py", 'DIFFUSE_COLOR_GLSL = "sp_kd * s.Cd"', 'DIFFUSE_COLOR_GLSL = "1.02 * sp_kd * s.Cd"',
     "k_d 2 % high on the GPU"),
    ("pipeline/lighting/lambert.py", "return L.E * params.diffuse * s.Cd", "return 1.02 * L.E * params.diffuse * s.Cd",
     "k_d 2 % high in the float64 reference"),
    ("pipeline/lights/base.py", 'return color.values(color_space) if', 'return color.values("display") if',
     "light colours sRGB-encoded in linear mode (GPU and reference alike)"),
    ("filters/transform.py", "normal_matrix = np.linalg.inv(linear).T", "normal_matrix = linear",
     "normals transformed by M instead of its inverse transpose"),
    ("pipeline/lighting/specular.py", "sp_pow(sp_lobe(s.n, L.l, s.v), sp_shininess)", "sp_pow(sp_lobe(s.n, L.l, s.v), 1.02 * sp_shininess)",
     "shininess 2 % high on the GPU"),
    ("pipeline/lights/point.py", '"inverse_square": " / (r * r)"', '"inverse_square": " / (1.02 * r * r)"',
     "1/r² falloff 2 % low on the GPU"),
    ("pipeline/lighting/gooch.py", "vec3 k_warm = sp_yellow + sp_beta * C;",
     "vec3 k_warm = sp_yellow + 1.02 * sp_beta * C;", "Gooch β 2 % high on the GPU"),
    ("pipeline/lighting/anisotropic.py", "float denominator = max(4.0 *", "float denominator = max(4.08 *",
     "Ward lobe 2 % low on the GPU"),
    ("pipeline/lighting/measured.py", "float phi_d = atan(dot(l, y), dot(l, x));", "float phi_d = atan(dot(l, x), dot(l, y));",
     "MERL φ_d measured from the wrong axis"),
    ("pipeline/shaders/compose.py", 'mapped = f"sp_decode_srgb({mapped})"', 'mapped = f"sp_decode_srgb({mapped}) * 1.02"',
     "colormap colours 2 % bright"),
    ("pipeline/values/colormap.py", "np.floor((np.nan_to_num(s, nan=lo) - lo) / (hi - lo) * n)",
     "np.rint((np.nan_to_num(s, nan=lo) - lo) / (hi - lo) * n)", "colormap entry rounded instead of floored (reference)"),
    ("pipeline/values/spectra.py", "return xyz_to_srgb() @ (self.cmf * self.daylight[:, None]).T", "return xyz_to_srgb() @ self.cmf.T",
     "spectral: bands converted without the D65 weight (GPU and reference alike)"),
    ("pipeline/values/spectra.py", "return s / float(s @ self.cmf[:, 1])", "return s / float(s.sum() * self.cmf[:, 1].mean())",
     "spectral: a light normalised by its total power, not by Σ S·ȳ"),
    ("pipeline/values/spectra.py", "((WAVELENGTHS - 380.0) * self.n / 350.0)", "((WAVELENGTHS - 379.0) * self.n / 350.0)",
     "spectral: band edges 1 nm off"),
    ("pipeline/shaders/compose.py", 'code += f"  for (sp_g = 0; sp_g < {groups}; ++sp_g) {{\\n"',
     'code += f"  for (sp_g = 0; sp_g < {groups - 1}; ++sp_g) {{\\n"', "spectral: the band loop stops a group early (GPU)"),
    ("pipeline/reference/shade.py", "        return group.uplift(rgb)\n", "        return group.uplift(rgb[:, ::-1])\n",
     "spectral: a colormap's colour uplifted with its channels swapped (reference)"),
    ("pipeline/reference/gbuffer.py", ".reshape(h, w)[::-1]", ".reshape(h, w)", "G-buffer rows read top-down (not flipped)"),
    ("pipeline/reference/gbuffer.py", "normals / np.where(length > 0, length, 1.0)", "0.98 * normals / np.where(length > 0, length, 1.0)",
     "G-buffer normals 2 % short"),
    ("pipeline/shaders/snippets.py", "ivec3(greaterThanEqual(b & ", "ivec3(greaterThan(b & ",
     "sRGB encode: the float32 where a code starts gets the code below (GPU)"),
    ("pipeline/shaders/compose.py", 'f"{name} += L.E * {weight}(s, L);"', 'f"{name} += {weight}(s, L);"',
     "summed light terms without the light's colour and intensity (GPU)"),
]
TESTS = ["tests/test_hand_values.py", "tests/test_lighting_reference.py", "tests/test_models_gpu.py",
         "tests/test_models_hand_values.py", "tests/test_colormap.py", "tests/test_vtk_peer.py", "tests/test_spectral.py",
         "tests/test_reference_gbuffer.py", "tests/test_srgb_encode.py"]


def run(mutation, tests: list[str]) -> tuple[bool, str]:
    path, old, new, _ = mutation
    with tempfile.TemporaryDirectory() as tmp:
        tree = Path(tmp) / "tree"
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", "-q", str(tree)], check=True)
        try:
            target = tree / path
            text = target.read_text()
            if old not in text:
                return False, f"text not found in {path}"
            target.write_text(text.replace(old, new, 1))
            env = dict(os.environ, PYTHONPATH=str(tree))
            result = subprocess.run([sys.executable, "-m", "pytest", "-q", "-x", *tests],
                                    cwd=tree, env=env, capture_output=True, text=True)
            failed = [line.split(" - ")[0].split(" ", 1)[1] for line in result.stdout.splitlines()
                      if line.startswith(("FAILED ", "ERROR "))]
            return bool(failed), failed[0] if failed else result.stdout.strip().splitlines()[-1]
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(tree)], check=True)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tests", nargs="+", default=TESTS)
    parser.add_argument("--match", default="", help="only the mutations whose description contains this")
    args = parser.parse_args()
    missed = 0
    print("| mutation | caught | first failing test |\n|---|---|---|")
    for mutation in (m for m in MUTATIONS if args.match in m[3]):
        caught, detail = run(mutation, args.tests)
        missed += not caught
        print(f"| {mutation[3]} | {'yes' if caught else 'NO'} | {detail} |", flush=True)
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main())
