"""``import shadepipe``: the public entry, whatever sits beside the user's script (docs/python.md, "Import")."""
from __future__ import annotations

import subprocess
import sys

import numpy as np

from pipeline.files.png import read_png
from tests.conftest import cli_env

SCRIPT = """\
import shadepipe
scene = shadepipe.load({"render": {"size": [40, 30], "background": "black"},
                        "objects": [{"source": {"primitive": "sphere", "resolution": 16}}]})
shadepipe.pipeline.files.png.write_png("out.png", scene.render())
import filters, pipeline
print(filters.__name__, filters is shadepipe.filters, pipeline.apply_material is shadepipe.apply_material,
      shadepipe.filters.decimate.__module__)
"""


def run_script(folder, text):
    (folder / "script.py").write_text(text)
    return subprocess.run([sys.executable, "script.py"], cwd=folder, capture_output=True, text=True, env=cli_env(), timeout=120)


def test_import_shadepipe_works_beside_a_users_own_filters_and_pipeline_modules(tmp_path):
    """A user's filters.py and pipeline.py beside the script (first on sys.path) do not hide
    shadepipe's packages: the script renders, quietly."""
    (tmp_path / "filters.py").write_text("raise RuntimeError('the user filters module was imported')\n")
    (tmp_path / "pipeline.py").write_text("raise RuntimeError('the user pipeline module was imported')\n")
    done = run_script(tmp_path, SCRIPT)
    assert done.returncode == 0 and done.stderr == "", done.stderr
    assert done.stdout.split() == ["filters", "True", "True", "filters.decimate"]
    image = read_png(tmp_path / "out.png")
    assert image.shape == (30, 40, 3) and np.any(image > 0)


def test_a_users_module_imported_first_is_a_clear_import_error(tmp_path):
    (tmp_path / "filters.py").write_text("NAME = 'mine'\n")
    done = run_script(tmp_path, "import filters\nimport shadepipe\n")
    assert done.returncode == 1
    assert done.stderr.strip().splitlines()[-1] == (
        f"ImportError: a module named 'filters' ({tmp_path / 'filters.py'}) was imported before shadepipe and is not "
        "shadepipe's filters package: rename your filters.py (e.g. my_filters.py), or import shadepipe first")


def test_shadepipe_names_the_same_api_as_pipeline():
    import pipeline
    import shadepipe

    assert set(shadepipe.__all__) == set(pipeline.__all__) | {"filters"}
    assert all(getattr(shadepipe, name) is getattr(pipeline, name) for name in pipeline.__all__)
