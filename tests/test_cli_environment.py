"""The command's environment and odd arguments never give a traceback: each case is
exit 2 with one line on stderr, or, for a stdout the reader closed, exit 2 and nothing."""
from __future__ import annotations

import importlib.util
import struct
import subprocess
import sys

import pytest

from pipeline.cli import main
from tests.conftest import cli_env


def one_line(capsys, argv, expected):
    assert main([str(a) for a in argv]) == 2
    err = capsys.readouterr().err
    assert err == expected + "\n", err


def cli(*args, stdout):
    return subprocess.run([sys.executable, "-m", "pipeline.cli", *map(str, args)], stdout=stdout,
                          stderr=subprocess.PIPE, text=True, timeout=120, env=cli_env())


def test_a_reader_that_closes_stdout_ends_the_command_quietly():
    """``shadepipe schema | head -c1``."""
    p = subprocess.Popen([sys.executable, "-m", "pipeline.cli", "schema"], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, env=cli_env())
    assert p.stdout.read(1) == b"{"
    p.stdout.close()
    assert p.wait(timeout=120) == 2
    assert p.stderr.read() == b""


def test_stdout_on_a_full_device_is_one_line(scene):
    with open("/dev/full", "w") as full:  # only written to, as the shell's `> /dev/full`
        for args in (["schema"], ["render", scene, "-o", "-"]):
            result = cli(*args, stdout=full)
            assert result.returncode == 2 and result.stderr == "stdout: cannot write: No space left on device\n"


def test_an_output_name_over_255_bytes(scene, tmp_path, capsys):
    long = tmp_path / ("a" * 300 + ".png")
    one_line(capsys, ["render", scene, "-o", long], f"-o {long}: a name in the path is 304 bytes long; at most 255")
    one_line(capsys, ["batch", scene, "-o", tmp_path / ("d" * 256)], f"-o {tmp_path / ('d' * 256)}: "
             "a name in the path is 256 bytes long; at most 255")


def test_compare_into_proc(scene, capsys):
    assert main(["compare", str(scene), "-o", "/proc"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("-o /proc: cannot write in the output folder: ") and err.count("\n") == 1


def test_a_nul_byte_in_a_file_name(scene, tmp_path, capsys):
    one_line(capsys, ["render", "s\0.yaml"], "s\\0.yaml: the pipeline file's name contains a NUL byte")
    one_line(capsys, ["render", scene, "-o", "a\0.png"], "-o a\\0.png: the name contains a NUL byte")
    for field, text, line in (
        ("render.output", 'render: {output: "a\\0.png"}\nobjects: [{source: {primitive: sphere}}]\n', 1),
        ("objects[0].source.file", 'objects: [{source: {file: "a\\0.ply"}}]\n', 1),
        ("objects[0].material.file", 'objects: [{source: {primitive: sphere}, material: {model: measured, file: "a\\0"}}]\n', 1),
    ):
        (tmp_path / "nul.yaml").write_text(text)
        assert main(["render", str(tmp_path / "nul.yaml")]) == 2
        (err,) = capsys.readouterr().err.splitlines()
        assert err.startswith(f"{tmp_path / 'nul.yaml'}:{line} {field}: ") and "NUL byte" in err


def test_dask_tls_is_refused_with_a_reason(scene, tmp_path, capsys):
    one_line(capsys, ["batch", scene, "-o", tmp_path / "out", "--dask", "tls://127.0.0.1:1"],
             "--dask tls://127.0.0.1:1: tls:// needs TLS certificates, which shadepipe takes no options for; "
             "use tcp://HOST:PORT (e.g. through an SSH tunnel)")
    assert not (tmp_path / "out").exists()


def test_a_sweep_value_that_contains_itself(scene, tmp_path, capsys):
    one_line(capsys, ["sweep", scene, "--set", "x=&a [*a]", "-o", tmp_path / "out"],
             "--set x=&a [*a]: a value contains itself (a YAML alias inside its own anchor)")


@pytest.mark.parametrize("cmap, package", [("algae", "cmocean"), ("fire", "colorcet"), ("glasbey", "colorcet")])
def test_a_colormap_whose_package_is_missing_names_the_package(tmp_path, capsys, cmap, package):
    if importlib.util.find_spec(package) is not None:
        pytest.skip(f"{package} is installed here")
    path = tmp_path / "c.yaml"
    path.write_text("objects:\n  - source: {primitive: sphere}\n"
                    f"    material: {{model: lambert, color: {{array: Normals, cmap: {cmap}}}}}\n")
    one_line(capsys, ["validate", path], f"{path}:3 objects[0].material.color.cmap: colormap {cmap!r} needs the package "
             f"{package}, which is not installed (pip install {package})")


def _ply(count_type: str, count_format: str, count) -> bytes:
    head = ("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            f"property float z\nelement face 1\nproperty list {count_type} int vertex_indices\nend_header\n").encode()
    return head + struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<" + count_format, count) + struct.pack("<3i", 0, 1, 2)


@pytest.mark.parametrize("count_type, fmt, count, reason", [
    ("float", "f", float("nan"), "PLY header line 8: a list's count must be an integer type (uchar, int, ...), got float"),
    ("uint", "I", 2**31, "the PLY file ends inside its face records (a list of 2147483648 items)"),
])
def test_a_ply_list_count_typed_float_or_beyond_2_31(tmp_path, capsys, count_type, fmt, count, reason):
    (tmp_path / "m.ply").write_bytes(_ply(count_type, fmt, count))
    path = tmp_path / "m.yaml"
    path.write_text("objects:\n  - source: {file: m.ply}\n")
    one_line(capsys, ["validate", path], f"{path}:2 objects[0].source: cannot read mesh file {tmp_path / 'm.ply'}: {reason}")


def test_a_400_digit_temperature(tmp_path, capsys):
    path = tmp_path / "t.yaml"
    path.write_text(f"objects:\n  - source: {{primitive: sphere}}\n    material: {{model: lambert, color: {{temperature: {'9' * 400}}}}}\n")
    assert main(["validate", str(path)]) == 2
    (err,) = capsys.readouterr().err.splitlines()
    assert err.startswith(f"{path}:3 objects[0].material.color.temperature: a number too large: '9999") and "(400 digits" in err
    assert len(err) < 300
