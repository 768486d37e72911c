"""The accuracy history: one row per commit, machine, case and metric (a second append of a
commit replaces it), and both regression rules fire on planted regressions and only there."""
import copy
import json

import fig_history
import history as history_cli
from conftest import FIX
from qsreport import history


def summary(commit, day, err=0.004, wall=10.0, machine="nightly-1"):
    return {"commit": commit, "date": f"2026-12-{day:02d}T20:00:00Z", "machine": machine, "mode": "full",
            "cases": [{"case": "sc_drag_c0125", "metric": "drag_K", "value": 4.3, "reference": 4.292,
                       "error": err, "tolerance": 0.02, "pass": err < 0.02, "wall_time_s": wall},
                      {"case": "channel", "metric": "profile_l2_error", "value": 1e-3, "reference": 0.0,
                       "error": 1e-3, "tolerance": 5e-3, "pass": True, "wall_time_s": 2.0}]}


def rows(db):
    return history.read(db)


def test_append_is_idempotent_per_commit(tmp_path):
    db = tmp_path / "h.sqlite"
    s = summary("aaa111", 1)
    assert history.append(db, s) == 2
    assert history.append(db, s) == 2
    assert len(rows(db)) == 2
    s2 = copy.deepcopy(s)
    s2["cases"][0]["error"] = 0.006  # re-run of the same commit: replaces, never duplicates
    history.append(db, s2)
    r = rows(db)
    assert len(r) == 2 and [x["error"] for x in r if x["case_name"] == "sc_drag_c0125"] == [0.006]
    history.append(db, summary("aaa111", 1, machine="laptop"))  # another machine is another row
    assert len(rows(db)) == 4


def test_cli_append(tmp_path):
    db = tmp_path / "h.sqlite"
    p = tmp_path / "summary.json"
    p.write_text(json.dumps(summary("bbb222", 2)))
    for _ in range(2):
        assert history_cli.main(["append", "--summary", str(p), "--db", str(db)]) == 0
    assert len(rows(db)) == 2
    assert history_cli.main(["append", "--summary", str(FIX / "validation/out/summary.json"), "--db", str(db)]) == 0
    assert history_cli.main(["check", "--db", str(db)]) == 0


def test_planted_regressions_are_flagged(tmp_path):
    db = tmp_path / "h.sqlite"
    # five steady runs (noise below both thresholds), then one just over both limits: the error
    # 0.25 * tolerance above the previous run (c4: 0.0041), the time 20 % over the median (10.2 s)
    for k, (err, wall) in enumerate([(0.004, 10.0), (0.0045, 10.5), (0.004, 9.8), (0.0042, 10.2), (0.0041, 11.0)]):
        history.append(db, summary(f"c{k}", k + 1, err, wall))
    assert history.regressions(rows(db)) == []
    history.append(db, summary("c5", 6, err=0.0041 + 0.25 * 0.02 + 1e-4, wall=10.2 * 1.2 + 0.1))
    flags = history.regressions(rows(db))
    assert {(f["rule"], f["case"], f["commit"], f["latest"]) for f in flags} == {
        ("error", "sc_drag_c0125", "c5", True), ("time", "sc_drag_c0125", "c5", True)}
    assert history_cli.main(["check", "--db", str(db)]) == 1
    # just under both limits: no flag (median of the last five is 10.2 s)
    history.append(db, summary("c5", 6, err=0.0041 + 0.25 * 0.02 - 1e-4, wall=10.2 * 1.2 - 0.1))
    assert history.regressions(rows(db)) == []


def test_time_rule_is_per_machine(tmp_path):
    db = tmp_path / "h.sqlite"
    for k in range(5):
        history.append(db, summary(f"c{k}", k + 1, wall=10.0))
    history.append(db, summary("c5", 6, wall=30.0, machine="slow-laptop"))  # first run there
    assert history.regressions(rows(db)) == []


def test_history_figures_show_the_flag(tmp_path):
    db = tmp_path / "h.sqlite"
    for k in range(5):
        history.append(db, summary(f"c{k}", k + 1))
    history.append(db, summary("c5", 6, err=0.02))
    sec = fig_history.draw(db, tmp_path / "out")
    assert len(sec.figures) == 2 and all(p.is_file() for p, _ in sec.figures)
    assert len(sec.flags) == 1 and "error rule" in sec.flags[0] and "sc_drag_c0125" in sec.flags[0]
