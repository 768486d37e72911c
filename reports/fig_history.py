#!/usr/bin/python3
"""Accuracy history across commits from the SQLite database that `make validate` appends to:
each case's error (over its tolerance) and wall time, with regressions flagged (rules in
qsreport/history.py, restated on the page).

    fig_history.py [--history reports/history.sqlite] [--out reports/out]
"""
import argparse
import sys
from pathlib import Path

from qsreport import history, style
from qsreport.html import Section

plt = style.plt


def _commit_axis(rows):
    order = []
    for r in rows:  # rows come oldest first
        if r["commit_id"] not in order:
            order.append(r["commit_id"])
    return {c: k for k, c in enumerate(order)}, order


def _ticks(ax, order):
    step = max(1, len(order) // 15)
    idx = list(range(0, len(order), step))
    ax.set_xticks(idx, [order[k][:8] for k in idx], rotation=45, ha="right", fontsize=8)
    ax.set_xlabel("commit (oldest to newest, by validation date)")


def draw(db, out_dir):
    sec = Section("Accuracy history")
    sec.intro = (f"Regression rules: (error) |error| grew by more than {history.ERROR_GROWTH:g} of the case's "
                 f"tolerance since the previous run on the same machine; (time) wall time more than "
                 f"{history.TIME_GROWTH:.0%} over the median of the last {history.TIME_WINDOW} earlier runs "
                 f"on the same machine. Database: {db}.")
    try:
        rows = history.read(db)
    except history.HistoryError as e:
        sec.notes.append(f"history skipped: {e}")
        return sec
    if not rows:
        sec.notes.append(f"history skipped: {db} is empty")
        return sec
    flags = history.regressions(rows)
    pos, order = _commit_axis(rows)
    flagged = {(f["commit"], f["machine"], f["case"], f["metric"], f["rule"]) for f in flags}
    ser = history.series(rows)
    n_leg = len(ser)
    wide = (9.6, 4.6) if n_leg > 6 else style.SIZE

    fig, ax = style.figure(size=wide)
    for k, ((machine, case, metric), s) in enumerate(sorted(ser.items())):
        pts = [(pos[r["commit_id"]], abs(r["error"]) / r["tolerance"], r) for r in s
               if r["error"] is not None and r["tolerance"]]
        if not pts:
            continue
        x, y = [p[0] for p in pts], [p[1] for p in pts]
        ax.plot(x, y, "o-", color=style.color(k), ms=4, lw=1, label=f"{case} ({metric})"
                + (f" @ {machine}" if len({m for m, _, _ in ser}) > 1 else ""))
        bad = [(a, b) for a, b, r in pts if (r["commit_id"], machine, case, metric, "error") in flagged]
        if bad:
            ax.plot(*zip(*bad), "o", ms=11, mfc="none", mec=style.REGRESSION, mew=2)
    ax.axhline(1.0, color="k", ls="--", lw=1, label="tolerance")
    ax.plot([], [], "o", ms=11, mfc="none", mec=style.REGRESSION, mew=2, label="regression (error rule)")
    _ticks(ax, order)
    ax.set_ylabel("|error| / tolerance (–)")
    ax.set_ylim(0, None)
    ax.set_title("Validation error across commits")
    if n_leg > 6:
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0))
    else:
        ax.legend(loc="best")
    sec.figures.append((style.save(fig, Path(out_dir) / "history_error.png"),
                        "each case's error over its own tolerance, so that all cases share one axis."))

    fig, ax = style.figure(size=wide)
    for k, ((machine, case, metric), s) in enumerate(sorted(ser.items())):
        if metric != sorted(m for (mm, c, m) in ser if mm == machine and c == case)[0]:
            continue  # one time line per case: the time repeats for each metric
        pts = [(pos[r["commit_id"]], r["wall_time_s"], r) for r in s if r["wall_time_s"]]
        if not pts:
            continue
        ax.semilogy([p[0] for p in pts], [p[1] for p in pts], "s-", color=style.color(k), ms=4, lw=1,
                    label=f"{case} @ {machine}")
        bad = [(a, b) for a, b, r in pts if any((r["commit_id"], machine, case, m, "time") in flagged
                                                for (mm, c, m) in ser if mm == machine and c == case)]
        if bad:
            ax.plot(*zip(*bad), "s", ms=11, mfc="none", mec=style.REGRESSION, mew=2)
    ax.plot([], [], "s", ms=11, mfc="none", mec=style.REGRESSION, mew=2, label="regression (time rule)")
    _ticks(ax, order)
    style.log_labels(ax)
    ax.set_ylabel("wall time per case (s)")
    ax.set_title("Validation run time across commits")
    if n_leg > 6:
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0))
    else:
        ax.legend(loc="best")
    sec.figures.append((style.save(fig, Path(out_dir) / "history_time.png"),
                        "wall time of each case, per machine (times compare only on one machine)."))

    for f in flags:
        if f["latest"]:
            sec.flags.append(f"REGRESSION ({f['rule']} rule) {f['case']}/{f['metric']} at {f['commit']} "
                             f"on {f['machine']}: {f['detail']}")
    sec.tables.append(("Every flagged run (latest runs first)",
                       ["commit", "date", "machine", "case", "metric", "rule", "why", "latest run"],
                       [[f["commit"], f["date"], f["machine"], f["case"], f["metric"], f["rule"], f["detail"],
                         f["latest"]] for f in flags]))
    if not flags:
        sec.notes.append("no regression by either rule")
    sec.tables.append(("Runs in the database", ["commits", "machines", "cases", "rows"],
                       [[len(order), len({r['machine'] for r in rows}), len({r['case_name'] for r in rows}), len(rows)]]))
    return sec


def main(argv=None):
    from history import DEFAULT_DB
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--history", default=DEFAULT_DB)
    p.add_argument("--out", default="reports/out")
    a = p.parse_args(argv)
    sec = draw(a.history, a.out)
    for n in sec.notes + sec.flags:
        print("note:", n, file=sys.stderr)
    for f, _ in sec.figures:
        print(f)


if __name__ == "__main__":
    main()
