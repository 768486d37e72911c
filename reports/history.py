#!/usr/bin/python3
"""Accuracy history: append a validation summary to the SQLite database, or list regressions.

    history.py append --summary validation/out/summary.json [--db reports/history.sqlite]
    history.py check [--db reports/history.sqlite]     (exit 1 when the latest runs regressed)

The commit, date and machine come from summary.json; appending the same commit and machine
again replaces its rows.
"""
import argparse
import sys

from qsreport import history, load

DEFAULT_DB = str(load.REPO / "reports" / "history.sqlite")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="cmd", required=True)
    a = sub.add_parser("append", help="append summary.json's metrics")
    a.add_argument("--summary", default="validation/out/summary.json")
    a.add_argument("--db", default=DEFAULT_DB)
    c = sub.add_parser("check", help="print regressions; exit 1 if a latest run regressed")
    c.add_argument("--db", default=DEFAULT_DB)
    args = p.parse_args(argv)
    try:
        if args.cmd == "append":
            s = load.read_json(args.summary)
            n = history.append(args.db, s)
            print(f"history: {n} metric(s) of commit {s['commit']} on {s['machine']} -> {args.db}")
            return 0
        flags = history.regressions(history.read(args.db))
        for f in flags:
            print(f"{'LATEST ' if f['latest'] else ''}{f['rule']}: {f['case']}/{f['metric']} at {f['commit']}: {f['detail']}")
        return 1 if any(f["latest"] for f in flags) else 0
    except (load.MissingInput, history.HistoryError) as e:
        print(f"history: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
