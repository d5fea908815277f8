"""A new verb is one module and one entry in ``pipeline.verbs.VERBS``: the command line offers
it, and every file its plan names passes the one output check before its run starts."""
from __future__ import annotations

import json
import os

import pytest

from pipeline.cli import main, parser
from pipeline.verbs import VERBS
from tests import _toy_verb

SCENE = {"render": {"size": [20, 20]}, "lights": [{"type": "directional", "direction": [0, 0, -1]}],
         "objects": [{"source": {"primitive": "sphere"}}, {"source": {"primitive": "sphere", "radius": 2}}]}


@pytest.fixture
def count(monkeypatch):
    monkeypatch.setitem(VERBS, "count", _toy_verb)


@pytest.fixture
def scene(tmp_path):
    path = tmp_path / "s.json"  # a pipeline file in JSON: a name the toy's output could take
    path.write_text(json.dumps(SCENE))
    return path


def files(folder):
    return {p.name: p.read_bytes() for p in folder.iterdir()}


def test_a_registered_verb_is_offered_by_the_command_line(count):
    assert "{render,init,validate,schema,compare,tune,batch,sweep,lobe,count}" in parser().format_usage()


def test_a_registered_verb_runs_and_writes_its_file(count, scene, tmp_path, capsys):
    assert main(["count", str(scene), "-o", str(tmp_path / "n.json")]) == 0
    assert json.loads((tmp_path / "n.json").read_text()) == {"generator": "shadepipe", "objects": 2, "lights": 1}
    assert capsys.readouterr().out == f"wrote {tmp_path / 'n.json'}\n"


@pytest.mark.parametrize("name, message", [
    ("s.json", "the output is an input file; choose another name"),
    ("hard.json", "the output is an input file; choose another name"),
    ("notes.json", "the output exists and is not a JSON report shadepipe wrote; not replaced (use --force to replace it)"),
    ("n.png", "the output must be a .json file, got 'n.png'"),
])
def test_what_a_registered_verb_plans_is_checked_before_it_runs(count, scene, tmp_path, capsys, name, message):
    os.link(scene, tmp_path / "hard.json")
    (tmp_path / "notes.json").write_text("my notes")
    before = files(tmp_path)
    assert main(["count", str(scene), "-o", str(tmp_path / name)]) == 2
    out, err = capsys.readouterr()
    assert err == f"-o {tmp_path / name}: {message}\n" and out == ""  # the run never started
    assert files(tmp_path) == before
