"""Other libraries' noise on stderr: VTK's log lines (``vtkTextureMapToCylinder ... Bad cylinder
axis``) for a texture mapping whose axis underflows, and matplotlib's missing-glyph warnings
for control characters in object names. Each run ends in one located line or a quiet success."""
from __future__ import annotations

import pytest

from tests.conftest import run_cli


@pytest.mark.parametrize("mapping, message", [
    ("{cylinder: {point1: [0, 0, 0], point2: [0, 0, 1e-170]}}", "cylinder's point2 is 1e-170 from point1"),
    ("{plane: {origin: [0, 0, 0], point_u: [1e-170, 0, 0], point_v: [0, 1, 0]}}", "plane's point_u is 1e-170 from its origin"),
])
def test_a_texture_mapping_vtk_cannot_make_is_one_located_line(tmp_path, mapping, message):
    scene = tmp_path / "s.yaml"
    scene.write_text(f"render: {{size: [40, 30]}}\nobjects:\n  - source: {{primitive: sphere, resolution: 8}}\n"
                     f"    filters: [{{texture_map: {mapping}}}]\n"
                     "    material: {model: lambert, texture: {checker: {squares: [4, 4]}}}\n")
    result = run_cli("render", scene, "-o", tmp_path / "o.png")
    assert result.returncode == 2
    assert result.stderr == (f"{scene}:4 objects[0].filters[0].texture_map: texture_map {message}; at least 1e-15 "
                             "(texture coordinates are distances over that length)\n")


def test_tune_draws_control_characters_in_a_name_as_escapes_quietly(tmp_path):
    scene = tmp_path / "s.yaml"
    scene.write_text('render: {size: [40, 30]}\nobjects:\n  - name: "bell\\x07\\x1b[31m\\ttab"\n'
                     "    source: {primitive: sphere, resolution: 8}\n")
    result = run_cli("tune", scene, "--max-error", "5", "-o", tmp_path / "t.yaml", "--report", tmp_path / "report")
    assert (result.returncode, result.stderr) == (0, "")
    assert "bell\\x07\\x1b[31m\\t" in result.stdout and "\x1b" not in result.stdout  # the table too
    assert [p.name for p in (tmp_path / "report").iterdir()] == ["trade_bell___31m_tab.png"]
