"""docs/measured-results.md is written from the outputs, not typed: a figure placed in a
result.json, a summary.json and a bench file appears in the page, and a missing output is said
to be missing."""
import json
import pathlib
import subprocess
import sys

SCRIPT = pathlib.Path(__file__).resolve().parents[1] / "measured_results.py"


def test_page_carries_the_outputs_figures(tmp_path):
    (tmp_path / "out/paper-200").mkdir(parents=True)
    (tmp_path / "out/paper-200/result.json").write_text(json.dumps({
        "commit": "abc123", "threads": 2, "grains": 200, "critical_gradient": 1.0123456,
        "critical_gradient_analytic_geometric": 1.02, "critical_gradient_motion": None,
        "lattice": {"nodes_per_d_min": 8, "collision": "trt", "solid_boundary": "halfway_bounce_back", "tau": 0.8,
                    "precision": "double"},
        "reference_flow": {"lbm_steps": 4321}, "stages": [{"name": "lbm_reference", "wall_time_s": 12.5}],
        "wall_time_s": 77.7}))
    (tmp_path / "validation/out").mkdir(parents=True)
    (tmp_path / "validation/out/summary.json").write_text(json.dumps({
        "mode": "quick", "commit": "abc123", "date": "today", "cases": [
            {"case": "sc_drag_c0125", "metric": "drag_K", "value": 4.3333, "reference": 4.292, "error": 0.0096,
             "tolerance": 0.05, "pass": True},
            {"case": "bad_input.x", "metric": "exit_status", "value": 2, "reference": 2, "error": 0, "tolerance": 0,
             "pass": False}]}))
    out = tmp_path / "docs/measured-results.md"
    out.parent.mkdir()
    subprocess.run([sys.executable, str(SCRIPT), "--root", str(tmp_path), "--out", "docs/measured-results.md"], check=True)
    text = out.read_text()
    assert "1.0123" in text and "-0.75" in text  # the intersection and its difference from 1.02, in %
    assert "4321 LBM steps" in text and "77.7" in text
    assert "| sc_drag_c0125 | drag_K | 4.333 | 4.292 |" in text
    assert "1/2 pass" in text and "0/1" in text  # the failing bad-input check is counted, not hidden
    assert "`out/paper-200-16/result.json` is missing" in text
    assert "`bench/out/lbm.json` is missing" in text
