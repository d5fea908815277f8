"""A plain render stays quiet and light: nothing on stderr even without SciPy, and
colour-science is imported only for what needs more than the sRGB curve (blackbodies)."""
import subprocess
import sys

import pytest

from tests.conftest import ROOT

SCENE = """\
render: {{size: [64, 48]}}
lights: [{{type: directional, direction: [0, 0, -1], color: {light}}}]
objects: [{{source: {{primitive: sphere}}}}]
"""

# Runs the CLI as the installed command does, optionally with SciPy made unimportable
# (a plain install: SciPy is only a test dependency).
PROGRAM = """\
import sys
if {hide_scipy}:
    sys.modules["scipy"] = None
from pipeline.cli import main
code = main()
print("colour imported:", "colour" in sys.modules)
sys.exit(code)
"""


@pytest.mark.parametrize("light, colour_needed", [("white", False), ("{temperature: 3000}", True)])
def test_render_without_scipy_prints_nothing_on_stderr(tmp_path, light, colour_needed):
    path = tmp_path / "scene.yaml"
    path.write_text(SCENE.format(light=light))
    result = subprocess.run(
        [sys.executable, "-c", PROGRAM.format(hide_scipy=True), "render", str(path), "-o", str(tmp_path / "out.png")],
        capture_output=True, text=True, cwd=ROOT, timeout=300,
    )
    assert result.returncode == 0, result.stderr
    assert result.stderr == ""
    assert f"colour imported: {colour_needed}" in result.stdout
