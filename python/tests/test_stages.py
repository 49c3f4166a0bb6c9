"""The stages one by one: fa.agd, fa.segment, fa.image_error and fa.run_experiment give what the
pipeline and the CLI give, with the same errors."""

import json
import os
import subprocess
import threading

import numpy as np
import pytest

import featureatlas as fa

DATA = os.environ.get("FEATUREATLAS_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "data"))
BUNNY = os.path.join(DATA, "bunny.obj")
TORUS = os.path.join(DATA, "tiny_torus.obj")
FAST = {"quality.image_error.enabled": False}


def ellipsoid(a=3.0, stacks=24, slices=32):
    """A closed ellipsoid with semi-axes (a, 1, 1), its poles on the x axis; rings i and
    stacks - i are mirror images in x = 0."""
    theta = np.pi * np.arange(1, stacks) / stacks
    phi = 2 * np.pi * np.arange(slices) / slices
    t, p = np.meshgrid(theta, phi, indexing="ij")
    rings = np.stack([a * np.cos(t), np.sin(t) * np.cos(p), np.sin(t) * np.sin(p)], axis=-1).reshape(-1, 3)
    V = np.vstack([[a, 0, 0], rings, [-a, 0, 0]])
    south = len(V) - 1
    ring = lambda i, j: 1 + i * slices + j % slices  # noqa: E731
    F = []
    for j in range(slices):
        F.append([0, ring(0, j), ring(0, j + 1)])
        F.append([south, ring(stacks - 2, j + 1), ring(stacks - 2, j)])
        for i in range(stacks - 2):
            F.append([ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)])
            F.append([ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)])
    return V, np.array(F)


def test_agd_is_largest_at_the_tips_and_smallest_at_the_waist():
    V, F = ellipsoid()
    field = fa.agd(V, F, sources=0)  # every vertex a source: the exact quadrature
    assert field.shape == (len(V),) and field.dtype == np.float64
    assert field.min() == 1.0
    assert abs(V[np.argmin(field), 0]) < 0.2  # on the waist ring, x = 0 (up to the rings' spacing)
    assert abs(V[np.argmax(field), 0]) == 3.0  # a pole
    assert field[0] == pytest.approx(field[-1], rel=1e-3)  # the two poles alike
    # A second copy, apart, is normalized on its own; a vertex in no face has no distance.
    V2 = np.vstack([V, V + [10, 0, 0], [[0, 5, 5]]])
    F2 = np.vstack([F, F + len(V)])
    two = fa.agd(V2, F2, sources=0)
    assert two[: len(V)].min() == 1.0 and two[len(V): 2 * len(V)].min() == 1.0
    assert np.isnan(two[-1])
    np.testing.assert_allclose(two[: len(V)], field, rtol=1e-12)


def test_agd_rejects_bad_settings_as_the_cli_does():
    V, F = ellipsoid(stacks=6, slices=8)
    with pytest.raises(fa.ConfigError, match="unknown geodesic solver 'dijkstra'"):
        fa.agd(V, F, solver="dijkstra")
    with pytest.raises(fa.InputError, match="face index out of range"):
        fa.agd(V, F + len(V))


@pytest.fixture(scope="module")
def bunny():
    return fa.load(BUNNY)


def test_segment_covers_every_face_once_with_the_charts_of_unwrap(bunny):
    V, F = bunny
    seg = fa.segment(V, F, overrides=FAST)
    assert seg.chart.shape == (len(F),) and seg.chart.dtype == np.int32
    assert np.array_equal(np.sort(seg.input_face), np.arange(len(F)))  # every face exactly once
    charts = seg.report["charts"]
    assert charts > 1 and np.array_equal(np.unique(seg.chart), np.arange(charts))
    assert seg.report["segmenter"] == "feature" and seg.region.max() + 1 == seg.report["regions"]
    atlas = fa.unwrap(V, F, overrides=FAST, seed=1)
    assert np.array_equal(seg.F, atlas.F) and np.array_equal(seg.chart, atlas.chart)
    # Another segmenter by configuration, as for unwrap.
    one = fa.segment(V, F, overrides={"segmenter.name": "disk-cut"})
    assert one.report["segmenter"] == "disk-cut" and one.report["charts"] == 1
    with pytest.raises(fa.ConfigError, match="unknown segmenter 'nope'"):
        fa.segment(V, F, overrides={"segmenter.name": "nope"})


def read_obj_atlas(path):
    """v, vt and f v/vt lines of the CLI's OBJ as (V, F, uv, uv_faces), numbers exactly as written."""
    V, uv, F, T = [], [], [], []
    for line in open(path):
        words = line.split()
        if not words:
            continue
        if words[0] == "v":
            V.append([float(x) for x in words[1:4]])
        elif words[0] == "vt":
            uv.append([float(x) for x in words[1:3]])
        elif words[0] == "f":
            corners = [w.split("/") for w in words[1:4]]
            F.append([int(c[0]) - 1 for c in corners])
            T.append([int(c[1]) - 1 for c in corners])
    return np.array(V), np.array(F), np.array(uv), np.array(T)


def test_image_error_of_the_clis_atlas_is_its_reports(tmp_path):
    cli = os.environ.get("FEATUREATLAS_CLI")
    if not cli:
        pytest.skip("FEATUREATLAS_CLI is not set (ctest sets it)")
    small = {"quality.image_error.sizes": [64, 128], "quality.image_error.image_size": 128,
             "quality.image_error.samples": 20000}
    obj, report = tmp_path / "bunny.obj", tmp_path / "bunny.json"
    sets = [arg for key, value in small.items() for arg in ("--set", f"{key}={json.dumps(value)}")]
    subprocess.run([cli, "--quiet", "unwrap", BUNNY, "-o", str(obj), "--report", str(report), "--seed", "3"] + sets,
                   check=True)
    expected = json.loads(report.read_text())["image_error"]
    V, F, uv, uv_faces = read_obj_atlas(obj)
    figures = fa.image_error(V, F, uv, uv_faces, overrides=small, seed=3)
    assert figures == expected and sorted(figures["sizes"]) == ["128", "64"]
    # Another seed draws other surface samples: the sampled figure moves, so the seed is used.
    other = fa.image_error(V, F, uv, uv_faces, overrides=small, seed=4)
    assert other != expected
    with pytest.raises(fa.InputError, match="image_error: the arrays do not fit together"):
        fa.image_error(V, F, uv, uv_faces[:-1], overrides=small)
    with pytest.raises(fa.ConfigError, match="unknown key 'size'"):
        fa.image_error(V, F, uv, uv_faces, overrides={"quality.image_error.size": 3})


def test_run_experiment_records_every_run_as_bench_does(tmp_path):
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")
    experiment = tmp_path / "tiny.yaml"
    experiment.write_text(
        "name: tiny\n"
        f"meshes: [{json.dumps(TORUS)}, bad.obj]\n"
        "set: {quality.image_error.enabled: false}\n"
        "variants:\n"
        "  - {name: gutter2, set: {packer.gutter: 2}}\n"
        "  - {name: gutter4, set: {packer.gutter: 4}}\n"
        "seeds: [1, 2]\n")
    stages = []
    records = fa.run_experiment(str(experiment), progress=lambda stage, fraction: stages.append(stage) or True)
    assert [r["index"] for r in records] == list(range(8))
    torus = [r for r in records if r["model"] == "tiny_torus"]
    assert [(r["variant"], r["seed"]) for r in torus] == [("gutter2", 1), ("gutter2", 2), ("gutter4", 1), ("gutter4", 2)]
    assert all(r["status"] == "ok" and r["experiment"] == "tiny" for r in torus)
    assert torus[2]["overrides"] == {"packer.gutter": 4}
    # Each run is unwrap with its configuration and seed.
    V, F = fa.load(TORUS)
    atlas = fa.unwrap(V, F, overrides={**FAST, "packer.gutter": 4}, seed=1)
    assert torus[2]["report"]["stretch"] == atlas.report["stretch"]
    assert torus[2]["report"]["packing"] == atlas.report["packing"]
    # The broken mesh fails its runs with the CLI's message, and the suite goes on.
    failed = [r for r in records if r["model"] == "bad"]
    assert len(failed) == 4 and all(r["status"] == "failed" and "out of range" in r["error"] for r in failed)
    assert any(stage.startswith(torus[0]["run"] + ": ") for stage in stages)
    # Shards as bench --shard: runs k with k mod n = i.
    shard = fa.run_experiment(str(experiment), shard=1, shards=3)
    assert [r["index"] for r in shard] == [1, 4, 7]
    experiment.write_text("meshes: [missing.obj]\n")
    with pytest.raises(fa.ConfigError, match="mesh 'missing.obj' .* is not a file"):
        fa.run_experiment(str(experiment))


def test_stages_release_the_gil_and_cancel():
    V, F = ellipsoid()
    done = threading.Event()
    ticks = 0

    def work():
        fa.agd(V, F, sources=0)
        done.set()

    worker = threading.Thread(target=work)
    worker.start()
    while not done.is_set():
        ticks += 1
    worker.join()
    assert ticks > 1000  # this thread ran all along

    with pytest.raises(fa.CancelledError, match="cancelled by the progress callback"):
        fa.agd(V, F, sources=0, progress=lambda stage, fraction: False)

    def raising(stage, fraction):
        raise KeyError("from the callback")

    with pytest.raises(KeyError, match="from the callback"):
        fa.segment(V, F, progress=raising)
