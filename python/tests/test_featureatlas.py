"""The Python module: numpy in and out, the CLI's atlas for the same seed, bad arrays rejected with
messages that say what is wrong, cancellation, and the GIL released while it works."""

import os
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import featureatlas as fa

DATA = os.environ.get("FEATUREATLAS_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "data"))
BUNNY = os.path.join(DATA, "bunny.obj")
# The image-based error is the CLI tests' business; here it would only slow the suite.
FAST = {"quality.image_error.enabled": False}


def grid(n=9):
    """An n×n grid of quads on a gently curved sheet, as (V, F) with F of shape (n², 4)."""
    i, j = np.meshgrid(np.arange(n + 1), np.arange(n + 1))
    V = np.stack([i.ravel(), j.ravel(), 0.05 * (i.ravel() ** 2 + j.ravel() ** 2)], axis=1).astype(float)
    v = (np.arange(n)[None, :] + (n + 1) * np.arange(n)[:, None]).ravel()
    F = np.stack([v, v + 1, v + n + 2, v + n + 1], axis=1)
    return V, F


@pytest.fixture(scope="module")
def bunny():
    return fa.load(BUNNY)


@pytest.fixture(scope="module")
def bunny_atlas(bunny):
    V, F = bunny
    return fa.unwrap(V, F, overrides=FAST, seed=1)


def test_load_gives_arrays(bunny):
    V, F = bunny
    assert V.dtype == np.float64 and V.shape == (5002, 3)
    assert F.dtype == np.int32 and F.shape == (10000, 3)
    assert F.min() == 0 and F.max() == len(V) - 1


def test_unwrap_gives_the_atlas_of_the_cli(bunny, bunny_atlas, tmp_path):
    atlas = bunny_atlas
    V, F = bunny
    assert atlas.uv.dtype == np.float64 and atlas.uv.shape[1] == 2
    assert atlas.uv_faces.shape == F.shape and atlas.uv_faces.dtype == np.int32
    assert atlas.chart.shape == (len(F),)
    assert np.array_equal(atlas.F, F) and np.array_equal(atlas.V, V)
    assert atlas.uv.min() >= 0.0 and atlas.uv.max() <= 1.0
    report = atlas.report
    assert isinstance(report, dict) and report["charts"] == atlas.chart.max() + 1 > 1
    assert report["input"]["format"] == "arrays" and report["seed"] == 1

    cli = os.environ.get("FEATUREATLAS_CLI")
    if not cli:
        pytest.skip("FEATUREATLAS_CLI is not set (ctest sets it)")
    cli_obj, api_obj = tmp_path / "cli.obj", tmp_path / "api.obj"
    subprocess.run([cli, "--quiet", "unwrap", BUNNY, "-o", str(cli_obj), "--seed", "1",
                    "--set", "quality.image_error.enabled=false"], check=True)
    fa.save(str(api_obj), atlas)
    assert cli_obj.read_bytes() == api_obj.read_bytes()
    # And the OBJ's vt lines are atlas.uv exactly (%.17g round-trips doubles).
    vt = np.array([[float(x) for x in line.split()[1:]] for line in cli_obj.read_text().splitlines()
                   if line.startswith("vt ")])
    assert np.array_equal(vt, atlas.uv)


def test_polygons_dtypes_and_config_forms():
    V, F = grid()
    atlas = fa.unwrap(V.astype(np.float32), F.astype(np.int64), overrides=["quality.image_error.enabled=false"],
                      seed=3, threads=1)
    assert atlas.F.shape == (2 * len(F), 3)
    assert np.array_equal(np.bincount(atlas.input_face), np.full(len(F), 2))
    assert atlas.report["seed"] == 3
    assert atlas.report["repairs"]["triangulated_polygons"] == len(F)
    text = fa.config(overrides={"packer.gutter": 5})
    assert "gutter: 5" in text
    again = fa.unwrap(V.astype(np.float32), F, config=text, overrides=FAST, seed=3, threads=2)
    assert again.report["plugins"]["packer"] == "grid"


@pytest.mark.parametrize("V, F, kind, words", [
    (np.zeros((4, 2)), [[0, 1, 2]], fa.InputError, "V must have shape (n, 3), not (4, 2)"),
    (np.zeros((4, 3)), np.array([[0.0, 1.0, 2.0]]), fa.InputError, "F must hold integers, not dtype float64"),
    (np.zeros((4, 3)), np.array([0, 1, 2]), fa.InputError, "F must have shape (m, 3)"),
    (np.eye(3), [[0, 1, 7]], fa.InputError, "face index out of range"),
    (np.eye(3), [[0, 1, 2**40]], fa.InputError, "is out of range"),
    (np.array([[0, 0, 0], [1, 0, np.nan], [0, 1, 0]]), [[0, 1, 2]], fa.InputError, "vertex 1 has a NaN"),
    (np.array(["a", "b", "c"]), [[0, 1, 2]], fa.InputError, "V must hold real numbers"),
])
def test_bad_arrays_are_rejected_clearly(V, F, kind, words):
    with pytest.raises(kind) as error:
        fa.unwrap(V, F, overrides=FAST)
    assert words in str(error.value)
    assert isinstance(error.value, fa.Error) and isinstance(error.value, ValueError)


def test_config_errors_name_the_key():
    V, F = grid(3)
    with pytest.raises(fa.ConfigError, match="unknown key 'gutters'; valid keys:"):
        fa.unwrap(V, F, overrides={"packer.gutters": 4})
    with pytest.raises(fa.ConfigError, match="threads must be >= 0"):
        fa.unwrap(V, F, threads=-2)


def test_progress_false_cancels(bunny):
    V, F = bunny
    stages = []

    def progress(stage, fraction):
        stages.append(stage)
        return stage != "parameterize"

    with pytest.raises(fa.CancelledError, match="cancelled by the progress callback"):
        fa.unwrap(V, F, overrides=FAST, progress=progress)
    assert stages[-1] == "parameterize" and "load" in stages


def test_ctrl_c_cancels():
    script = ("import sys, featureatlas as fa\n"
              "V, F = fa.load(sys.argv[1])\n"
              "print('started', flush=True)\n"
              "fa.unwrap(V, F, overrides={'quality.image_error.enabled': False})\n"
              "print('finished', flush=True)\n")
    child = subprocess.Popen([sys.executable, "-c", script, BUNNY], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True, env=dict(os.environ))
    assert child.stdout.readline().strip() == "started"
    time.sleep(0.3)
    child.send_signal(signal.SIGINT)
    sent = time.monotonic()
    out, err = child.communicate(timeout=60)
    assert time.monotonic() - sent < 1.5
    assert "finished" not in out and "KeyboardInterrupt" in err


def test_an_exception_in_the_callback_reaches_the_caller():
    V, F = grid()

    def progress(stage, fraction):
        raise KeyError("from the callback")

    with pytest.raises(KeyError, match="from the callback"):
        fa.unwrap(V, F, overrides=FAST, progress=progress)


def test_the_gil_is_released_while_it_works():
    V, F = grid(12)
    done = threading.Event()
    ticks = 0

    def work():
        fa.unwrap(V, F, overrides=FAST)
        done.set()

    worker = threading.Thread(target=work)
    worker.start()
    while not done.is_set():
        ticks += 1
    worker.join()
    assert ticks > 1000  # this thread ran all along


def test_save_then_load(bunny_atlas, tmp_path):
    path = tmp_path / "atlas.obj"
    fa.save(str(path), bunny_atlas)
    V, F = fa.load(str(path))
    assert np.array_equal(V, bunny_atlas.V) and np.array_equal(F, bunny_atlas.F)
    with pytest.raises(fa.InputError, match="no such file|cannot open|missing"):
        fa.load(str(tmp_path / "missing.obj"))


def test_save_gltf_then_load(bunny_atlas, tmp_path):
    for name in ("atlas.gltf", "atlas.glb"):
        fa.save(str(tmp_path / name), bunny_atlas)
        V, F = fa.load(str(tmp_path / name))
        # glTF stores float32 positions, numbered in order of first use; the faces come back in
        # order, every corner where it was.
        assert len(V) == len(bunny_atlas.V) and len(F) == len(bunny_atlas.F)
        assert np.array_equal(V[F], bunny_atlas.V[bunny_atlas.F].astype(np.float32).astype(np.float64))
    (tmp_path / "bad.glb").write_bytes(b"glTF\x02\x00\x00\x00")
    with pytest.raises(fa.InputError, match="bad.glb: not a valid glTF file"):
        fa.load(str(tmp_path / "bad.glb"))


def test_plugins_and_version():
    plugins = fa.plugins()
    assert "green-lagrange" in plugins["stretch metric"]
    assert "grid" in plugins["packer"] and "feature" in plugins["segmenter"]
    assert fa.__version__.count(".") == 2


def test_stretch_measures_a_layout_as_the_report_does(bunny_atlas):
    atlas = bunny_atlas
    figures = fa.stretch(atlas.V, atlas.F, atlas.uv, atlas.uv_faces, chart=atlas.chart)
    assert figures == atlas.report["stretch"]
    one = fa.stretch(atlas.V, atlas.F, atlas.uv, atlas.uv_faces, chart=atlas.chart, metrics=["sander-l2"])
    assert list(one["metrics"]) == ["sander-l2"]
    with pytest.raises(fa.InputError, match="do not fit together"):
        fa.stretch(atlas.V, atlas.F, atlas.uv, atlas.uv_faces[:-1])
    with pytest.raises(fa.ConfigError, match="unknown stretch metric 'nope'"):
        fa.stretch(atlas.V, atlas.F, atlas.uv, atlas.uv_faces, metrics=["nope"])
