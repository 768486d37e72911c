"""The accuracy history: every `make validate` appends its summary.json to an SQLite database
(one row per commit, machine, case and metric; appending the same commit again replaces its
rows), and regressions are flagged by two rules:

- error: |error| grew by more than a quarter of the tolerance over the previous run of that case
  and metric on the same machine;
- time: wall time exceeds by more than 20 % the median of the last (up to) five earlier runs of
  that case on the same machine (times are only comparable on one machine).
"""
import sqlite3
import statistics
from pathlib import Path

ERROR_GROWTH = 0.25   # fraction of the tolerance
TIME_GROWTH = 0.20    # over the median
TIME_WINDOW = 5       # earlier runs in the median

SCHEMA = """
CREATE TABLE IF NOT EXISTS metrics (
  commit_id   TEXT NOT NULL,
  date        TEXT NOT NULL,
  machine     TEXT NOT NULL,
  mode        TEXT,
  case_name   TEXT NOT NULL,
  metric      TEXT NOT NULL,
  value       REAL,
  reference   REAL,
  error       REAL,
  tolerance   REAL,
  pass        INTEGER,
  wall_time_s REAL,
  PRIMARY KEY (commit_id, machine, case_name, metric)
)"""
COLUMNS = ("commit_id", "date", "machine", "mode", "case_name", "metric", "value", "reference",
           "error", "tolerance", "pass", "wall_time_s")


class HistoryError(Exception):
    pass


def connect(db):
    db = Path(db)
    db.parent.mkdir(parents=True, exist_ok=True)
    con = sqlite3.connect(db)
    con.execute(SCHEMA)
    return con


def _num(v):
    return float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else None


def append(db, summary):
    """Add one summary.json (parsed) to the database; returns the number of rows written."""
    for k in ("commit", "date", "machine"):
        if not summary.get(k):
            raise HistoryError(f"summary.json has no '{k}'")
    rows = []
    for c in summary.get("cases") or []:
        if not c.get("case") or not c.get("metric"):
            raise HistoryError(f"summary.json case without 'case' or 'metric': {c}")
        rows.append((str(summary["commit"]), str(summary["date"]), str(summary["machine"]),
                     summary.get("mode"), str(c["case"]), str(c["metric"]), _num(c.get("value")),
                     _num(c.get("reference")), _num(c.get("error")), _num(c.get("tolerance")),
                     None if c.get("pass") is None else int(bool(c["pass"])), _num(c.get("wall_time_s"))))
    with connect(db) as con:
        con.executemany(f"INSERT OR REPLACE INTO metrics ({','.join(COLUMNS)}) "
                        f"VALUES ({','.join('?' * len(COLUMNS))})", rows)
    con.close()
    return len(rows)


def read(db):
    """All rows as dicts, oldest first (by date, then commit)."""
    if not Path(db).is_file():
        raise HistoryError(f"{db}: no history database yet")
    con = connect(db)
    cur = con.execute(f"SELECT {','.join(COLUMNS)} FROM metrics ORDER BY date, commit_id, case_name, metric")
    out = [dict(zip(COLUMNS, r)) for r in cur.fetchall()]
    con.close()
    return out


def series(rows):
    """(machine, case, metric) -> its rows, oldest first."""
    out = {}
    for r in rows:
        out.setdefault((r["machine"], r["case_name"], r["metric"]), []).append(r)
    return out


def regressions(rows):
    """Every run that breaks a rule, as dicts with the rule, a sentence saying why and whether it
    is the latest run of its series (what a nightly reader acts on)."""
    flags = []
    for (machine, case, metric), s in series(rows).items():
        for j in range(1, len(s)):
            r, prev = s[j], s[j - 1]
            base = {"commit": r["commit_id"], "date": r["date"], "machine": machine, "case": case,
                    "metric": metric, "latest": j == len(s) - 1}
            if r["error"] is not None and prev["error"] is not None and r["tolerance"]:
                growth = abs(r["error"]) - abs(prev["error"])
                if growth > ERROR_GROWTH * abs(r["tolerance"]):
                    flags.append({**base, "rule": "error", "detail":
                                  f"|error| {abs(prev['error']):.4g} -> {abs(r['error']):.4g} (+{growth:.3g}) "
                                  f"grew by more than {ERROR_GROWTH:g} of the tolerance {r['tolerance']:.4g} "
                                  f"since {prev['commit_id']}"})
            earlier = [p["wall_time_s"] for p in s[max(0, j - TIME_WINDOW):j] if p["wall_time_s"] is not None]
            if r["wall_time_s"] is not None and earlier:
                med = statistics.median(earlier)
                if med > 0 and r["wall_time_s"] > (1 + TIME_GROWTH) * med:
                    flags.append({**base, "rule": "time", "detail":
                                  f"wall time {r['wall_time_s']:.4g} s is {r['wall_time_s'] / med - 1:+.0%} over "
                                  f"the median {med:.4g} s of the last {len(earlier)} run(s) on {machine} "
                                  f"(limit +{TIME_GROWTH:.0%})"})
    return sorted(flags, key=lambda f: (not f["latest"], f["date"], f["case"]), reverse=False)


MOVED_ERROR = 0.05   # of the tolerance: a change in |error| worth a line on the first screen
MOVED_TIME = 0.20    # relative change in wall time worth a line


def changes_since_last(rows):
    """What moved between the last two runs on the machine of the latest run: (machine,
    previous commit, latest commit, lines), a line per case and metric whose |error| moved by
    more than MOVED_ERROR of its tolerance, whose wall time moved by more than MOVED_TIME, that
    changed pass/fail, or that is new or gone. None with fewer than two runs there."""
    if not rows:
        return None
    machine = rows[-1]["machine"]
    mine = [r for r in rows if r["machine"] == machine]
    commits = []
    for r in mine:  # in date order
        if not commits or commits[-1] != r["commit_id"]:
            if r["commit_id"] in commits:
                commits.remove(r["commit_id"])
            commits.append(r["commit_id"])
    if len(commits) < 2:
        return None
    prev_c, last_c = commits[-2], commits[-1]
    prev = {(r["case_name"], r["metric"]): r for r in mine if r["commit_id"] == prev_c}
    last = {(r["case_name"], r["metric"]): r for r in mine if r["commit_id"] == last_c}
    lines = []
    for k in sorted(set(prev) | set(last)):
        a, b = prev.get(k), last.get(k)
        name = f"{k[0]} / {k[1]}"
        if a is None:
            lines.append({"case": name, "what": "new", "detail": f"error {b['error']}, pass {bool(b['pass'])}"})
            continue
        if b is None:
            lines.append({"case": name, "what": "gone", "detail": f"was error {a['error']}"})
            continue
        if a["pass"] != b["pass"]:
            lines.append({"case": name, "what": "now passes" if b["pass"] else "now FAILS",
                          "detail": f"error {a['error']} -> {b['error']} (tolerance {b['tolerance']})"})
        elif a["error"] is not None and b["error"] is not None and b["tolerance"]:
            d = abs(b["error"]) - abs(a["error"])
            if abs(d) > MOVED_ERROR * abs(b["tolerance"]):
                lines.append({"case": name, "what": "error " + ("up" if d > 0 else "down"),
                              "detail": f"|error| {abs(a['error']):.4g} -> {abs(b['error']):.4g} "
                                        f"({d / abs(b['tolerance']):+.2f} of the tolerance {b['tolerance']:.3g})"})
        ta, tb = a["wall_time_s"], b["wall_time_s"]
        if ta and tb and abs(tb / ta - 1) > MOVED_TIME:
            lines.append({"case": name, "what": "time " + ("up" if tb > ta else "down"),
                          "detail": f"{ta:.3g} s -> {tb:.3g} s ({tb / ta - 1:+.0%})"})
    return {"machine": machine, "from": prev_c, "to": last_c, "lines": lines}
