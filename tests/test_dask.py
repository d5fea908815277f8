"""Batches on Dask distributed: a LocalCluster started by the CLI, and a running scheduler joined."""
import numpy as np
import pytest
from distributed import Client, LocalCluster

import pipeline
from pipeline.cli import main
from tests.conftest import run_cli
from tests.test_batch import cli, small


@pytest.fixture(scope="module")
def rendered(tmp_path_factory):
    folder = tmp_path_factory.mktemp("dask")
    files = [small(folder, "ball"), small(folder, "can", "cylinder", "lambert")]
    for file in files:
        assert run_cli("render", file, "-o", folder / f"{file.stem}.png").returncode == 0
    return folder, files


def test_batch_on_a_local_cluster(rendered, tmp_path):
    folder, files = rendered
    bad = folder / "bad.yaml"
    bad.write_text("version: 1\nobjects: []\n")
    result = cli("batch", *files, bad, "-o", tmp_path, "--dask", "local:1")
    assert result.returncode == 2, result.stderr
    assert result.stderr.splitlines() == [f"{bad}:2 objects: a scene needs at least one object"]
    for file in files:
        assert (tmp_path / f"{file.stem}.png").read_bytes() == (folder / f"{file.stem}.png").read_bytes()


def test_joining_a_scheduler_with_shared_output_and_render_many(rendered, tmp_path):
    folder, files = rendered
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster, timeout="60s") as client:
        result = cli("batch", *files, "-o", tmp_path, "--dask", cluster.scheduler_address, "--shared-output", "-q")
        assert result.returncode == 0, result.stderr
        for file in files:
            assert (tmp_path / f"{file.stem}.png").read_bytes() == (folder / f"{file.stem}.png").read_bytes()
        got = dict((str(spec), image) for spec, image in pipeline.render_many(files, dask=client))
        for file in files:
            np.testing.assert_array_equal(got[str(file)], pipeline.load(file).render())


def test_bad_dask_addresses_are_one_line(rendered, tmp_path, capsys):
    _, files = rendered
    for address, message in {
        "local:0": "--dask local:0: expected local:N (N worker processes here) or tcp://HOST:PORT (a running scheduler)",
        "tcp://127.0.0.1:1": "--dask tcp://127.0.0.1:1: cannot reach the scheduler: ",
    }.items():
        assert main(["batch", str(files[0]), "-o", str(tmp_path), "--dask", address]) == 2
        err = capsys.readouterr().err
        assert err.startswith(message) and len(err.splitlines()) == 1, err
