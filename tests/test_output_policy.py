"""One output policy for every verb (README.md, "Command line"): no output replaces an input of the scene (by
path, through a link, by inode), a special file, or a file of another kind; each refusal is
one line, exit 2, before anything renders, and leaves every file as it was."""
from __future__ import annotations

import io
import json
import os
import stat

import numpy as np

import pytest
import pyvista as pv

from pipeline.cli import main
from pipeline.files.marks import is_ours, mark_mesh, marked
from pipeline.files.outputs import OutputError, write_bytes
from pipeline.files.png import png_bytes, read_png
from pipeline.lighting import merl
from tests._brdfs import lambert_table
from tests.conftest import run_cli

SCENE = "render: {size: [40, 30]}\nobjects:\n  - source: {primitive: sphere, resolution: 8}\n"
MESH_SCENE = "render: {size: [40, 30]}\nobjects:\n  - source: {file: m.vtp}\n"
MERL_SCENE = "render: {size: [40, 30]}\nobjects:\n  - source: {primitive: sphere, resolution: 8}\n" \
             "    material: {model: measured, file: b.binary}\n"


def snapshot(*paths):
    """What a user would check: each path's inode, kind and bytes (or its link target)."""
    out = {}
    for p in paths:
        st = os.lstat(p)
        content = os.readlink(p) if stat.S_ISLNK(st.st_mode) else (p.read_bytes() if stat.S_ISREG(st.st_mode) else None)
        out[str(p)] = (st.st_ino, stat.S_IFMT(st.st_mode), content)
    return out


def refused(capsys, argv, line, *untouched):
    before = snapshot(*untouched)
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err == line + "\n"
    assert snapshot(*untouched) == before


@pytest.fixture(scope="module")
def merl_table(tmp_path_factory):
    path = tmp_path_factory.mktemp("merl") / "b.binary"
    merl.write(path, lambert_table([0.8, 0.5, 0.2]))
    return path


@pytest.fixture
def merl_scene(tmp_path, merl_table):
    os.link(merl_table, tmp_path / "b.binary")  # a hard link: no copy of 35 MB per test
    (tmp_path / "scene.yaml").write_text(MERL_SCENE)
    return tmp_path / "scene.yaml"


# -- lobe --csv ---------------------------------------------------------------------------

def test_lobe_csv_never_replaces_the_merl_table(merl_scene, tmp_path, capsys):
    table = tmp_path / "b.binary"
    os.symlink(table, tmp_path / "table.csv")
    for csv in (table, tmp_path / "table.csv"):
        line = (f"--csv {csv}: the output must be a .csv file, got 'b.binary'" if csv == table
                else f"--csv {csv}: the output is an input file; choose another name")
        refused(capsys, ["lobe", str(merl_scene), "-o", str(tmp_path / "l.png"), "--csv", str(csv), "--force"], line,
                table, tmp_path / "table.csv")
    assert not (tmp_path / "l.png").exists()


def test_lobe_csv_never_replaces_a_fifo_or_a_device(tmp_path, capsys):
    (tmp_path / "scene.yaml").write_text(SCENE)
    os.mkfifo(tmp_path / "pipe.csv")
    specials = [tmp_path / "pipe.csv"]
    if os.geteuid() == 0:  # a copy of /dev/full's node: the real one must not be put at risk
        os.mknod(tmp_path / "full.csv", 0o666 | stat.S_IFCHR, os.makedev(1, 7))
        specials.append(tmp_path / "full.csv")
    for special in specials:
        line = f"--csv {special}: the output exists and is not a regular file (a device, FIFO or socket); never replaced"
        refused(capsys, ["lobe", str(tmp_path / "scene.yaml"), "-o", str(tmp_path / "l.png"), "--csv", str(special),
                         "--force"], line, special)


def test_lobe_csv_replaces_its_own_csv_and_other_files_only_with_force(tmp_path, capsys):
    (tmp_path / "scene.yaml").write_text(SCENE)
    notes = tmp_path / "notes.csv"
    notes.write_text("a,b\n1,2\n")
    line = f"--csv {notes}: the output exists and is not the lobe's CSV; not replaced (use --force to replace it)"
    refused(capsys, ["lobe", str(tmp_path / "scene.yaml"), "-o", str(tmp_path / "l.png"), "--csv", str(notes)], line, notes)
    args = ["lobe", str(tmp_path / "scene.yaml"), "-o", str(tmp_path / "l.png"), "--csv", str(notes), "--step", "45"]
    assert main(args + ["--force"]) == 0 and notes.read_text().startswith("theta_out_deg,")
    assert main(args) == 0  # its own CSV again: replaced without --force
    capsys.readouterr()


# -- batch and sweep ------------------------------------------------------------------------

def test_batch_never_writes_over_a_pipeline_file_named_like_its_output(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "s.png").write_text(SCENE)
    refused(capsys, ["batch", "s.png", "-o", "."], "-o .: s.png: the output is an input file; choose another name",
            tmp_path / "s.png")


def test_batch_never_writes_through_a_link_to_an_input(tmp_path, capsys):
    (tmp_path / "scene.yaml").write_text(SCENE)
    (tmp_path / "out").mkdir()
    os.symlink("../scene.yaml", tmp_path / "out" / "scene.png")
    out = tmp_path / "out"
    refused(capsys, ["batch", str(tmp_path / "scene.yaml"), "-o", str(out)],
            f"-o {out}: scene.png: the output is an input file; choose another name",
            tmp_path / "scene.yaml", out / "scene.png")


def test_batch_checks_every_output_against_every_scenes_meshes_before_rendering(tmp_path, capsys):
    pv.Sphere(theta_resolution=8, phi_resolution=8).save(tmp_path / "m.vtp")
    (tmp_path / "a.yaml").write_text(SCENE)
    (tmp_path / "b.yaml").write_text(MESH_SCENE)
    out = tmp_path / "out"
    out.mkdir()
    os.link(tmp_path / "m.vtp", out / "a.png")  # a's output is a hard link of b's mesh
    refused(capsys, ["batch", str(tmp_path / "a.yaml"), str(tmp_path / "b.yaml"), "-o", str(out)],
            f"-o {out}: a.png: the output is an input file; choose another name", tmp_path / "m.vtp")
    assert sorted(p.name for p in out.iterdir()) == ["a.png"]  # b, which would render, did not


def test_batch_never_replaces_a_file_that_is_not_a_png(tmp_path, capsys):
    (tmp_path / "scene.yaml").write_text(SCENE)
    (tmp_path / "out").mkdir()
    (tmp_path / "out" / "scene.png").write_text("my notes")
    out = tmp_path / "out"
    refused(capsys, ["batch", str(tmp_path / "scene.yaml"), "-o", str(out)],
            f"-o {out}: scene.png: the output exists and is not a PNG shadepipe wrote; not replaced (use --force to replace it)",
            out / "scene.png")


def test_sweep_checks_the_sheet_and_every_variant(tmp_path, capsys):
    (tmp_path / "scene.yaml").write_text(SCENE)
    out = tmp_path / "out"
    out.mkdir()
    argv = ["sweep", str(tmp_path / "scene.yaml"), "--set", "objects[0].source.radius=1,2", "-o", str(out)]
    os.symlink(tmp_path / "scene.yaml", out / "sheet.png")
    refused(capsys, argv, f"-o {out}: sheet.png: the output is an input file; choose another name",
            tmp_path / "scene.yaml", out / "sheet.png")
    os.unlink(out / "sheet.png")
    os.mkfifo(out / "scene-1.png")
    refused(capsys, argv, f"-o {out}: scene-1.png: the output exists and is not a regular file (a device, FIFO or socket); "
            "never replaced", out / "scene-1.png")
    assert sorted(p.name for p in out.iterdir()) == ["scene-1.png"]


def test_sweep_protects_a_mesh_that_only_a_variant_names(tmp_path, capsys):
    pv.Sphere(theta_resolution=8, phi_resolution=8).save(tmp_path / "m.vtp")
    (tmp_path / "scene.yaml").write_text(SCENE)
    out = tmp_path / "out"
    out.mkdir()
    os.symlink(tmp_path / "m.vtp", out / "scene-0.png")
    refused(capsys, ["sweep", str(tmp_path / "scene.yaml"), "--set", "objects[0].source={file: m.vtp}", "-o", str(out)],
            f"-o {out}: scene-0.png: the output is an input file; choose another name", tmp_path / "m.vtp")


# -- compare -o -----------------------------------------------------------------------------

def test_compare_never_replaces_the_scene_through_report_json(tmp_path, capsys):
    (tmp_path / "scene.yaml").write_text(SCENE)
    out = tmp_path / "out"
    out.mkdir()
    os.symlink(tmp_path / "scene.yaml", out / "report.json")
    refused(capsys, ["compare", str(tmp_path / "scene.yaml"), "-o", str(out)],
            f"-o {out}: report.json: the output is an input file; choose another name", tmp_path / "scene.yaml")
    os.unlink(out / "report.json")
    (out / "report.json").write_text(SCENE)  # a scene named report.json
    refused(capsys, ["compare", str(out / "report.json"), "-o", str(out)],
            f"-o {out}: report.json: the output is an input file; choose another name", out / "report.json")


def test_compare_never_blocks_on_a_fifo_named_report_json(tmp_path):
    (tmp_path / "scene.yaml").write_text(SCENE)
    os.mkfifo(tmp_path / "report.json")
    result = run_cli("compare", tmp_path / "scene.yaml", "-o", tmp_path)  # run_cli times out: a hang fails
    assert result.returncode == 2
    assert result.stderr == f"-o {tmp_path}: report.json: the output exists and is not a regular file " \
                            "(a device, FIFO or socket); never replaced\n"
    assert stat.S_ISFIFO(os.lstat(tmp_path / "report.json").st_mode)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["report.json", "scene.yaml"]


# -- render --force -------------------------------------------------------------------------

def test_render_force_never_writes_through_a_link_onto_a_mesh_or_table(tmp_path, capsys, merl_table):
    pv.Sphere(theta_resolution=8, phi_resolution=8).save(tmp_path / "m.vtp")
    (tmp_path / "scene.yaml").write_text(MESH_SCENE)
    os.symlink("m.vtp", tmp_path / "m.png")
    refused(capsys, ["render", str(tmp_path / "scene.yaml"), "-o", str(tmp_path / "m.png"), "--force"],
            f"-o {tmp_path / 'm.png'}: the output is an input file; choose another name", tmp_path / "m.vtp")
    os.link(tmp_path / "m.vtp", tmp_path / "hard.png")
    refused(capsys, ["render", str(tmp_path / "scene.yaml"), "-o", str(tmp_path / "hard.png"), "--force"],
            f"-o {tmp_path / 'hard.png'}: the output is an input file; choose another name", tmp_path / "m.vtp")
    (tmp_path / "merl.yaml").write_text(MERL_SCENE.replace("b.binary", str(merl_table)))
    os.symlink(merl_table, tmp_path / "b.png")
    refused(capsys, ["render", str(tmp_path / "merl.yaml"), "-o", str(tmp_path / "b.png"), "--force"],
            f"-o {tmp_path / 'b.png'}: the output is an input file; choose another name", merl_table)


def test_a_write_never_replaces_a_special_file_or_an_input(tmp_path):
    os.mkfifo(tmp_path / "pipe.png")
    with pytest.raises(OutputError, match="not a regular file"):
        write_bytes(tmp_path / "pipe.png", b"x")
    (tmp_path / "in.yaml").write_text(SCENE)
    os.symlink("in.yaml", tmp_path / "link.png")
    with pytest.raises(OutputError, match="is an input file"):
        write_bytes(tmp_path / "link.png", b"x", [tmp_path / "in.yaml"])
    assert (tmp_path / "in.yaml").read_text() == SCENE
    assert sorted(p.name for p in tmp_path.iterdir()) == ["in.yaml", "link.png", "pipe.png"]


# -- package: -------------------------------------------------------------------------------

@pytest.mark.parametrize("package, file, message", [
    ("this", "x.ply", "package 'this' is not installed (or is not a package)"),
    ("this.zen", "x.ply", "package 'this.zen' is not a top-level package name (like pyvista); "
                          "submodules are not looked into (finding one imports its parents)"),
    ("pyvista", "../../../etc/passwd.ply", "'../../../etc/passwd.ply' is outside package pyvista's folder {folder}"),
])
def test_package_finds_files_without_importing_anything(tmp_path, package, file, message):
    import importlib.util

    folder = os.path.realpath(next(iter(importlib.util.find_spec("pyvista").submodule_search_locations)))
    path = tmp_path / "scene.yaml"
    path.write_text(f"objects:\n  - source: {{file: {file!r}, package: {package}}}\n")
    result = run_cli("validate", path)
    assert result.returncode == 2 and result.stdout == ""  # no Zen of Python
    assert result.stderr == f"{path}:2 objects[0].source: {message.format(folder=folder)}\n"


# -- every verb -----------------------------------------------------------------------------

#: Per verb, a command line (``{scene}``: a one-sphere s.yaml, ``{tmp}``: its folder, with a sphere m.vtp) whose output
#: ``{tmp}/NAME`` exists holding something else, and the one line that refuses it before any
#: work; None for a verb that writes no file. A new verb adds its line here.
EVERY_VERB = {
    "render": (["render", "{scene}", "-o", "{tmp}/notes.png"], "notes.png",
               "-o {tmp}/notes.png: the output exists and is not a PNG shadepipe wrote; not replaced (use --force to replace it)"),
    "init": (["init", "{tmp}/m.vtp", "-o", "{tmp}/notes.yaml"], "notes.yaml",
             "-o {tmp}/notes.yaml: the output exists; not replaced (use --force to replace it)"),
    "validate": None,
    "schema": None,
    "compare": (["compare", "{scene}", "-o", "{tmp}"], "report.json",
                "-o {tmp}: report.json: the output exists and is not a JSON report shadepipe wrote; not replaced (use --force to replace it)"),
    "tune": (["tune", "{scene}", "--max-error", "5", "-o", "{tmp}/notes.yaml"], "notes.yaml",
             "-o {tmp}/notes.yaml: the output exists and is not a pipeline file shadepipe tune wrote; not replaced "
             "(use --force to replace it)"),
    "batch": (["batch", "{scene}", "-o", "{tmp}"], "s.png",
              "-o {tmp}: s.png: the output exists and is not a PNG shadepipe wrote; not replaced (use --force to replace it)"),
    "sweep": (["sweep", "{scene}", "--set", "objects[0].source.radius=1,2", "-o", "{tmp}"], "sheet.png",
              "-o {tmp}: sheet.png: the output exists and is not a PNG shadepipe wrote; not replaced (use --force to replace it)"),
    "lobe": (["lobe", "{scene}", "-o", "{tmp}/notes.png"], "notes.png",
             "-o {tmp}/notes.png: the output exists and is not a PNG shadepipe wrote; not replaced (use --force to replace it)"),
}


def test_every_verb_has_a_case():
    from pipeline.verbs import VERBS

    assert list(EVERY_VERB) == list(VERBS)


@pytest.mark.parametrize("verb", EVERY_VERB)
def test_every_verb_checks_what_it_writes_before_any_work(verb, tmp_path, capsys):
    (tmp_path / "s.yaml").write_text(SCENE)
    pv.Sphere(theta_resolution=8, phi_resolution=8).save(tmp_path / "m.vtp")
    before = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    case = EVERY_VERB[verb]
    if case is None:  # writes nothing at all
        assert main([verb] + ([str(tmp_path / "s.yaml")] if verb != "schema" else [])) == 0
    else:
        argv, name, line = case
        (tmp_path / name).write_text("my notes")
        before[name] = b"my notes"
        refused(capsys, [a.format(scene=tmp_path / "s.yaml", tmp=tmp_path) for a in argv], line.format(tmp=tmp_path))
    capsys.readouterr()
    assert {p.name: p.read_bytes() for p in tmp_path.iterdir()} == before


def vtp_bytes(tmp_path, mark: bool) -> bytes:
    mesh = pv.Sphere(theta_resolution=6, phi_resolution=6)
    (mark_mesh(mesh) if mark else mesh).save(tmp_path / "m.vtp")
    return (tmp_path / "m.vtp").read_bytes()


def matplotlib_png() -> bytes:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    buffer = io.BytesIO()
    fig = plt.figure(figsize=(1, 1))
    fig.savefig(buffer, format="png")
    plt.close(fig)
    return buffer.getvalue()


@pytest.mark.parametrize("suffix, make, replaced", [
    (".png", lambda tmp: png_bytes(np.zeros((4, 4, 3), np.uint8)), True),  # shadepipe's: marked
    (".png", lambda tmp: marked(matplotlib_png(), ".png"), True),  # a plot shadepipe wrote
    (".png", lambda tmp: matplotlib_png(), False),  # a user's own plot: a PNG, not shadepipe's
    (".png", lambda tmp: png_bytes(np.zeros((4, 4, 3), np.uint8)).replace(b"shadepipe", b"shadepipf"), False),
    (".json", lambda tmp: b'{"generator": "shadepipe", "mean": 1}', True),
    (".json", lambda tmp: b'{"mean": 1}', False),  # a JSON object of someone else's
    (".json", lambda tmp: b'{"generator": "other tool"}', False),
    (".json", lambda tmp: b'[{"generator": "shadepipe"}]', False),
    (".json", lambda tmp: b"", False),
    (".vtp", lambda tmp: vtp_bytes(tmp, mark=True), True),
    (".vtp", lambda tmp: vtp_bytes(tmp, mark=False), False),  # a VTK mesh of the user's
    (".vtp", lambda tmp: b"<html><body>notes</body></html>", False),
    (".yaml", lambda tmp: b"# shadepipe tune: tuned from scene.yaml\nobjects: []\n", True),
    (".yaml", lambda tmp: b"objects: []\n# shadepipe tune\n", False),
])
def test_a_file_is_replaced_without_force_only_when_shadepipe_marked_it(tmp_path, suffix, make, replaced):
    """Replaced without --force: only files carrying shadepipe's mark (a PNG text chunk, a JSON
    generator key, a VTK field array, the tuned file's first line), not any file of the format."""
    from pipeline.files.outputs import output_problem

    target = tmp_path / f"out{suffix}"
    target.write_bytes(make(tmp_path))
    problem = output_problem(target, suffix=suffix)
    assert (problem is None) == replaced, problem
    if not replaced:
        assert problem.startswith("the output exists and is not ") and "use --force to replace it" in problem
        assert output_problem(target, suffix=suffix, force=True) is None


def test_every_file_written_carries_the_mark_and_still_reads(tmp_path):
    """The mark does not change what a reader sees: the PNG's pixels, the JSON's other keys."""
    image = np.arange(48, dtype=np.uint8).reshape(4, 4, 3)
    write_bytes(tmp_path / "a.png", png_bytes(image))
    np.testing.assert_array_equal(read_png(tmp_path / "a.png"), image)
    write_bytes(tmp_path / "r.json", b'{"mean": 1, "objects": [2]}')
    assert json.loads((tmp_path / "r.json").read_text()) == {"generator": "shadepipe", "mean": 1, "objects": [2]}
    write_bytes(tmp_path / "p.png", matplotlib_png())
    assert is_ours(tmp_path / "p.png", ".png") and is_ours(tmp_path / "r.json", ".json")


def test_a_name_one_byte_too_long_is_a_message_not_an_os_error(tmp_path):
    from pipeline.files.outputs import NAME_MAX, name_problem

    assert name_problem(tmp_path / ("a" * (NAME_MAX - 4) + ".png")) is None
    assert name_problem(tmp_path / ("a" * (NAME_MAX - 3) + ".png")) == f"a name in the path is {NAME_MAX + 1} bytes long; at most {NAME_MAX}"


def test_batch_never_takes_a_fifo_as_its_output_folder(tmp_path, capsys):
    (tmp_path / "scene.yaml").write_text(SCENE)
    os.mkfifo(tmp_path / "out")
    refused(capsys, ["batch", str(tmp_path / "scene.yaml"), "-o", str(tmp_path / "out")],
            f"-o {tmp_path / 'out'}: exists and is not a folder", tmp_path / "scene.yaml")


@pytest.mark.parametrize("verb", [v for v, case in EVERY_VERB.items() if case is not None])
def test_every_verb_replaces_a_file_that_is_not_its_own_with_force(verb, tmp_path, capsys):
    """Every verb that writes takes ``--force``; what it writes then carries shadepipe's mark."""
    (tmp_path / "s.yaml").write_text(SCENE)
    pv.Sphere(theta_resolution=8, phi_resolution=8).save(tmp_path / "m.vtp")
    argv, name, _ = EVERY_VERB[verb]
    (tmp_path / name).write_text("my notes")
    assert main([a.format(scene=tmp_path / "s.yaml", tmp=tmp_path) for a in argv] + ["--force"]) == 0
    assert is_ours(tmp_path / name, (tmp_path / name).suffix)
    assert capsys.readouterr().err == ""


def test_outputs_never_replace_a_block_of_the_multiblock_the_scene_reads(tmp_path, capsys):
    """Every block a .vtm names is an input: ``render -o out.png --force`` through a link to
    one is refused, and so is tune writing a decimated mesh named as one."""
    (tmp_path / "parts").mkdir()
    pv.MultiBlock([pv.Sphere(theta_resolution=8, phi_resolution=8), pv.Cube(center=(2, 0, 0))]).save(tmp_path / "parts.vtm")
    blocks = sorted((tmp_path / "parts").iterdir())
    assert len(blocks) == 2
    (tmp_path / "s.yaml").write_text("render: {size: [40, 30]}\nobjects:\n  - source: {file: parts.vtm}\n")
    os.symlink(blocks[0], tmp_path / "out.png")
    refused(capsys, ["render", str(tmp_path / "s.yaml"), "-o", str(tmp_path / "out.png"), "--force"],
            f"-o {tmp_path / 'out.png'}: the output is an input file; choose another name", *blocks, tmp_path / "out.png")


def test_compare_and_tune_leave_a_users_files_of_their_format_alone(tmp_path, capsys):
    """A user's own report.json (a JSON object) in compare's folder and a user's .vtp where tune
    would write its decimated mesh: refused without --force, byte for byte as they were."""
    (tmp_path / "s.yaml").write_text(SCENE)
    (tmp_path / "report.json").write_text('{"my": "results"}')
    refused(capsys, ["compare", str(tmp_path / "s.yaml"), "-o", str(tmp_path)],
            f"-o {tmp_path}: report.json: the output exists and is not a JSON report shadepipe wrote; not replaced "
            "(use --force to replace it)", tmp_path / "report.json")
    scan = pv.Sphere(theta_resolution=40, phi_resolution=40)
    for folder in (tmp_path / "first", tmp_path / "second"):
        folder.mkdir()
        scan.save(folder / "scan.vtp")
        (folder / "m.yaml").write_text("render: {size: [60, 40]}\nobjects:\n  - name: scan\n    source: {file: scan.vtp}\n")
    tune = ["tune", "m.yaml", "--max-error", "50", "-o", "tuned.yaml"]
    assert main([tune[0], str(tmp_path / "first" / "m.yaml"), *tune[2:5], str(tmp_path / "first" / "tuned.yaml")]) == 0
    written = [p.name for p in (tmp_path / "first").glob("tuned-scan-*.vtp")]
    assert len(written) == 1
    scan.save(tmp_path / "second" / written[0])  # the user's own mesh, under the name tune picks
    capsys.readouterr()
    refused(capsys, [tune[0], str(tmp_path / "second" / "m.yaml"), *tune[2:5], str(tmp_path / "second" / "tuned.yaml")],
            f"-o {tmp_path / 'second' / 'tuned.yaml'}: {written[0]}: the output exists and is not a mesh shadepipe tune wrote; "
            "not replaced (use --force to replace it)", tmp_path / "second" / written[0])
    assert not (tmp_path / "second" / "tuned.yaml").exists()
