"""The Python module against the command line and the exact solutions.

Run from anywhere: PYTHONPATH=build/python /usr/bin/python3 -m pytest -q python/tests
(QS_BUILD=DIR picks another build folder; without either, the module and the command line of
the build that `import quicksand` finds, else of build/, are used). Each scene runs once per
session through the module and once through the command line (module-scoped fixtures), about a
minute in all on 2 cores.
"""

from __future__ import annotations

import importlib.util
import json
import math
import os
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]


def _build_dir() -> Path:
    if os.environ.get("QS_BUILD"):
        return Path(os.environ["QS_BUILD"]).resolve()
    spec = importlib.util.find_spec("quicksand")
    if spec is not None and spec.origin:
        candidate = Path(spec.origin).resolve().parents[2]  # BUILD/python/quicksand/__init__.py
        if (candidate / "bin" / "quicksand").exists():
            return candidate
    return ROOT / "build"


BUILD = _build_dir()
CLI = BUILD / "bin" / "quicksand"
sys.path.insert(0, str(BUILD / "python"))  # the module of the same build as the CLI
sys.path.insert(0, str(ROOT / "validation"))

import qsrun  # noqa: E402  (the harness's one runner)
import quicksand  # noqa: E402

# Fields that measure the run, not its result, the build's commit (test_version_matches_cli
# checks that the module and the command line come from the same one) and the command (a
# Python call here, a command line there).
TIMING_KEYS = {"wall_time_s", "peak_memory_mib", "mlups", "mlups_sweep", "commit", "command"}


def scene_path(rel: str) -> str:
    return str(ROOT / "scenes" / rel)


def cli_run(scene: str, out: Path, sets=()) -> dict:
    return qsrun.run(CLI, scene, out, sets, overwrite=False, cwd=ROOT, check=True).result()


def strip_timing(j):
    if isinstance(j, dict):
        return {k: strip_timing(v) for k, v in j.items() if k not in TIMING_KEYS}
    if isinstance(j, list):
        return [strip_timing(v) for v in j]
    return j


def csv_text(table: dict, digits: int) -> str:
    """A table re-written as the drivers write it: {:.10g} ({:.17g} for spheres)."""
    cols = list(table)
    lines = [",".join(cols)]
    for row in zip(*(table[c] for c in cols)):
        lines.append(",".join(format(float(v), f".{digits}g") for v in row))
    return "\n".join(lines) + "\n"


def assert_same_run(module_result: quicksand.Result, cli_result: dict):
    # Same scene, same code path (src/app's drivers), same thread count: every number is the
    # same double, so exact equality, timing fields aside.
    assert strip_timing(dict(module_result)) == strip_timing(cli_result)


def assert_tables_match_files(r: quicksand.Result, out: Path, names):
    for name in names:
        digits = 17 if name in ("spheres", "initial_spheres") else 10
        assert name in r.arrays, name
        assert csv_text(r.arrays[name], digits) == (out / f"{name}.csv").read_text(), name


def both(tmp_path_factory, scene: str, overrides=None):
    """The scene through the module (its own out folder) and through the command line."""
    sets = [] if overrides is None else quicksand._override_lines(overrides)
    mod_out = tmp_path_factory.mktemp("module")
    r = quicksand.run(scene, overrides, out=mod_out)
    cli_out = tmp_path_factory.mktemp("cli")
    return r, mod_out, cli_run(scene, cli_out, sets), cli_out


# ---------------------------------------------------------------- channel


@pytest.fixture(scope="module")
def channel(tmp_path_factory):
    return both(tmp_path_factory, scene_path("flow/channel.toml"))


def test_channel_matches_exact_poiseuille(channel):
    r = channel[0]
    p = r.profile
    assert p is not None and set(p) == {"x", "u", "u_exact"}
    assert len(p["x"]) == 16  # nodes_per_width
    # The exact profile from the arrays themselves: u = G x (W - x) / (2 mu) at the node centres.
    G, mu, W = 10.0, 1000.0 * 1.0e-6, 1.0e-3
    exact = G * p["x"] * (W - p["x"]) / (2 * mu)
    np.testing.assert_allclose(p["u_exact"], exact, rtol=1e-12)  # the driver's own exact column
    # TRT with Lambda = 3/16 and halfway bounce-back puts the wall exactly halfway, so plane
    # Poiseuille is reproduced to round-off at any tau (README: exact to 1e-10); what is left is the
    # steady-state tolerance (run.tolerance = 1e-10): 2.3e-10 relative in L2 here.
    err = np.sqrt(np.sum((p["u"] - exact) ** 2) / np.sum(exact**2))
    assert err < 1e-9
    assert r["profile_l2_error"] == pytest.approx(err, rel=1e-6)
    assert r["converged"] is True
    assert r["lattice"]["collision"] == "trt"


def test_channel_equals_cli(channel):
    r, mod_out, cli, cli_out = channel
    assert_same_run(r, cli)
    assert_tables_match_files(r, cli_out, ["profile"])
    # The module wrote the same files into its own folder.
    assert (mod_out / "profile.csv").read_text() == (cli_out / "profile.csv").read_text()
    assert strip_timing(json.loads((mod_out / "result.json").read_text())) == strip_timing(cli)
    assert r.out == mod_out


# ---------------------------------------------------------------- packing


@pytest.fixture(scope="module")
def packing(tmp_path_factory):
    return both(tmp_path_factory, scene_path("packing/small-60.toml"))


def test_packing_equals_cli(packing):
    r, _, cli, cli_out = packing
    assert r["kind"] == "packing"
    assert 0.3 < r["porosity"] < 0.6
    assert r["porosity"] == cli["porosity"]
    assert r["coordination"] == cli["coordination"]
    assert_same_run(r, cli)
    assert_tables_match_files(r, cli_out, ["spheres", "initial_spheres"])
    assert len(r.spheres["d"]) == r["grains"]["count"]
    assert r.forces is None and r.stress is None and r.profile is None


# ---------------------------------------------------------------- quick condition


@pytest.fixture(scope="module")
def quick(tmp_path_factory):
    return both(tmp_path_factory, scene_path("quick/fcc-30.toml"))


def test_quick_equals_cli(quick):
    r, _, cli, cli_out = quick
    for key in ("critical_gradient", "critical_gradient_analytic", "porosity_lattice", "porosity_geometric"):
        assert r[key] == cli[key], key
    assert_same_run(r, cli)
    assert_tables_match_files(r, cli_out, ["forces", "stress", "spheres"])


def test_quick_arrays(quick):
    r = quick[0]
    n = r["grains"]
    assert n == 30
    f, s, sph = r.forces, r.stress, r.spheres
    assert list(f) == ["id", "d", "x", "y", "z", "fx", "fy", "fz", "fz_over_weight"]
    assert all(a.dtype == np.float64 and a.ndim == 1 and len(a) == n for a in f.values())
    np.testing.assert_array_equal(f["id"], np.arange(n))
    np.testing.assert_array_equal(sph["d"], f["d"])
    # The seepage force pushes up; the grains' sum equals result.json's reference flow total.
    assert np.all(f["fz"] > 0)
    assert np.sum(f["fz"]) == pytest.approx(r["reference_flow"]["total_force"][2], rel=1e-3)
    # stress: every ramp point times every slice.
    assert len(s["i"]) == len(r["ramp"]) * len(r["slice_fits"])
    assert set(np.unique(s["slice"])) == set(range(len(r["slice_fits"])))
    # The classical critical gradient from the lattice porosity, (rho_s/rho_w - 1)(1 - n).
    assert r["critical_gradient_analytic"] == pytest.approx((2600 / 1000 - 1) * (1 - r["porosity_lattice"]), rel=1e-12)
    assert math.isfinite(r["critical_gradient"])


# ---------------------------------------------------------------- dicts, overrides, errors


def test_dict_scene_with_overrides():
    scene = tomllib.loads(Path(scene_path("flow/channel.toml")).read_text())
    scene["geometry"]["nodes_per_width"] = 8
    r = quicksand.run(scene, {"lattice.tau": 0.8})
    assert r["scene"] == "<dict>" and r.out is None
    assert r["lattice"]["tau"] == 0.8 and r["lattice"]["nx"] == 8
    assert len(r.profile["u"]) == 8
    # TRT: the steady state does not depend on tau, still exact.
    err = np.max(np.abs(r.profile["u"] - r.profile["u_exact"])) / np.max(r.profile["u_exact"])
    assert err < 1e-8
    # The same as the file with --set, through the command line's reading of the overrides.
    r2 = quicksand.run(scene_path("flow/channel.toml"), ["geometry.nodes_per_width=8", "lattice.tau=0.8"])
    assert strip_timing({k: v for k, v in r.items() if k != "scene"}) == strip_timing(
        {k: v for k, v in r2.items() if k != "scene"})


def test_an_earlier_runs_folder_needs_overwrite(tmp_path):
    scene = tomllib.loads(Path(scene_path("flow/channel.toml")).read_text())
    scene["geometry"]["nodes_per_width"] = 8
    r = quicksand.run(scene, out=tmp_path)
    assert (tmp_path / "scene.resolved.toml").is_file() and r["files"][-1] == "result.json"
    with pytest.raises(quicksand.InputError, match="holds another run's files.*--overwrite"):
        quicksand.run(scene, out=tmp_path)
    r2 = quicksand.run(scene, {"lattice.tau": 0.8}, out=tmp_path, overwrite=True)
    assert r2["lattice"]["tau"] == 0.8 and r2["command"].startswith("python: quicksand.run(")
    # The resolved scene runs as is and gives the same figures.
    r3 = quicksand.run(str(tmp_path / "scene.resolved.toml"))
    assert strip_timing({k: v for k, v in r3.items() if k != "scene"}) == strip_timing(
        {k: v for k, v in r2.items() if k != "scene"})


def test_bad_value_raises_input_error():
    with pytest.raises(quicksand.InputError, match=r"lattice\.tau") as e:
        quicksand.run(scene_path("flow/channel.toml"), {"lattice.tau": 0.4})
    assert isinstance(e.value, ValueError)
    with pytest.raises(quicksand.InputError, match=r"unknown key 'lattice\.tua' \(did you mean lattice\.tau\?\)"):
        quicksand.run(scene_path("flow/channel.toml"), {"lattice.tua": 0.8})
    with pytest.raises(quicksand.InputError, match="scene file not found"):
        quicksand.run(scene_path("flow/no-such-scene.toml"))
    with pytest.raises(quicksand.InputError, match=r"geometry\.width"):
        quicksand.run({"kind": "flow", "geometry": {"type": "channel", "width": None}})
    assert issubclass(quicksand.DivergenceError, RuntimeError)


# ---------------------------------------------------------------- schemes, version


def test_schemes_match_cli():
    # The module's cards are the command line's `schemes --json`, traits included.
    out = qsrun.call(CLI, ["schemes", "--json"], check=True).stdout
    cli = json.loads(out)
    mod = quicksand.schemes()
    assert mod == cli and cli
    for s in mod:
        assert {"kind", "name", "order", "summary", "reference", "caveats", "claimed_order",
                "needs_wall_distance", "tau_free_steady", "validation_tau"} <= set(s)
        assert s["claimed_order"] > 0
    assert {"bgk", "trt", "halfway_bounce_back", "bouzidi", "zou_he"} <= {s["name"] for s in mod}


def test_keys_and_template_match_cli():
    for args, text in ((["keys"], quicksand.keys()), (["keys", "--markdown"], quicksand.keys(markdown=True)),
                       (["template", "packing"], quicksand.template("packing"))):
        assert qsrun.call(CLI, args, check=True).stdout == text
    with pytest.raises(quicksand.InputError, match="unknown scene kind 'sand'"):
        quicksand.template("sand")


def test_version_matches_cli():
    out = qsrun.call(CLI, ["--version"], check=True).stdout
    assert out.split()[:2] == ["quicksand", quicksand.__version__]
    assert quicksand.version() == quicksand.__version__
    assert f"commit {quicksand.commit()}\n" in out, (
        f"the module ({quicksand.commit()}) and {CLI} are not from the same build: rebuild both")
    assert out == f"quicksand {quicksand.build_info()}\n"
