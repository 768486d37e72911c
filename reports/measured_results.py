#!/usr/bin/python3
"""Writes docs/measured-results.md from the outputs that hold the figures: the paper scene's
result.json (make run, make paper), the validation summary (make validate-quick / validate) and
the benchmark (make bench). Nothing is typed in: each table names the file and the commit it came
from, and a missing output is listed as missing.

    measured_results.py [--root DIR] [--out docs/measured-results.md]
"""
import argparse
import json
import pathlib
import sys


def load(path):
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return None


def fmt(v, spec=".4g"):
    if v is None:
        return "-"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, (int, float)):
        return format(v, spec)
    return str(v)


def table(head, rows):
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    out += ["| " + " | ".join(fmt(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def paper_section(root, rel, title):
    j = load(root / rel)
    if j is None:
        return f"## {title}\n\n`{rel}` is missing: run the target that writes it.\n"
    ic = j.get("critical_gradient_analytic_geometric")
    rows = []
    for label, key in [("slice-line intersection", "critical_gradient"), ("mean zero crossing", "critical_gradient_zero_crossing"),
                       ("bottom slice's zero crossing (Terzaghi)", "critical_gradient_terzaghi"),
                       ("bulk motion (bisected)", "critical_gradient_motion"), ("force balance, sample", "critical_gradient_force_balance"),
                       ("force balance, every grain", "critical_gradient_assembly_balance")]:
        v = j.get(key)
        rows.append([label, fmt(v, ".5g"), None if v is None or not ic else fmt(100 * (v / ic - 1), "+.2f")])
    band = j.get("bulk_band")
    if band:  # against the band's own classical value: the bulk goes quick at its local gradient
        rows.append(["intersection in the bulk band's gradient, vs the band's classical value",
                     fmt(band.get("critical_gradient_local"), ".5g"), fmt(100 * band.get("relative_difference", 0.0), "+.2f")])
    rows.append(["classical (rho_s - rho_w)(1 - n)/rho_w, geometric n", fmt(ic, ".5g"), "0"])
    rows.append(["classical, lattice n", fmt(j.get("critical_gradient_analytic"), ".5g"), None])
    lat = j.get("lattice", {})
    ref = j.get("reference_flow", {})
    stages = [[s["name"], s["wall_time_s"]] for s in j.get("stages", [])]
    return "\n".join([
        f"## {title}",
        "",
        f"From `{rel}` (commit {j.get('commit', '?')}, {j.get('threads', '?')} threads): {j.get('grains')} grains, "
        f"{fmt(lat.get('nodes_per_d_min'))} nodes per d_min, {lat.get('collision')}/{lat.get('solid_boundary')} at tau "
        f"{fmt(lat.get('tau'))}, {lat.get('precision')}; porosity {fmt(j.get('porosity_lattice'))} (lattice) / "
        f"{fmt(j.get('porosity_geometric'))} (geometric); reference solve {ref.get('lbm_steps')} LBM steps.",
        "",
        table(["critical gradient", "value", "vs classical (%)"], rows),
        "",
        "Wall times are the run's own: on a shared machine, an upper bound.",
        "",
        table(["stage", "wall time (s)"], stages + [["total", j.get("wall_time_s")]]),
        "",
    ])


def validation_section(root, rel):
    j = load(root / rel)
    if j is None:
        return f"## Validation\n\n`{rel}` is missing: run `make validate-quick` or `make validate`.\n"
    cases = j.get("cases", [])
    passed = sum(1 for c in cases if c.get("pass"))
    rows = [[c["case"], c.get("metric"), c.get("value"), c.get("reference"), c.get("error"), c.get("tolerance"),
             "pass" if c.get("pass") else "FAIL"] for c in cases if not c["case"].startswith("bad_input.")]
    bad = [c for c in cases if c["case"].startswith("bad_input.")]
    return "\n".join([
        "## Validation",
        "",
        f"From `{rel}` ({j.get('mode')} mode, commit {j.get('commit', '?')}, {j.get('date', '?')}): {passed}/{len(cases)} pass; "
        f"the bad-input checks: {sum(1 for c in bad if c.get('pass'))}/{len(bad)}. Each case's reference, tolerance and "
        "why: validation/README.md and the case folders.",
        "",
        table(["case", "metric", "value", "reference", "error", "tolerance", ""], rows),
        "",
    ])


def bench_section(root, rel):
    j = load(root / rel)
    if j is None:
        return f"## Speed\n\n`{rel}` is missing: run `make bench`.\n"
    keys = [("quicksand, double (fluid-node MLUPS)", "quicksand_double_mlups"), ("quicksand, float", "quicksand_float_mlups"),
            ("Palabos, 2 ranks", "palabos_mlups"), ("quicksand / Palabos", "ratio_quicksand_over_palabos"),
            ("float / double", "ratio_float_over_double"), ("bytes per update, double", "bytes_per_update_double"),
            ("machine bandwidth, copy (GB/s)", "bandwidth_copy_gbs"),
            ("machine bandwidth, streaming-store copy (GB/s)", "bandwidth_copy_streaming_stores_gbs"),
            ("share of the bandwidth roofline, double", "roofline_fraction_double"),
            ("share of the bandwidth roofline, float", "roofline_fraction_float"),
            ("quicksand, double, one thread", "single_thread_double_mlups"),
            ("2 threads / 1, double (2: not bandwidth-bound)", "thread_scaling_double"),
            ("quicksand, float, one thread", "single_thread_float_mlups"),
            ("2 threads / 1, float", "thread_scaling_float")]
    return "\n".join([
        "## Speed",
        "",
        f"From `{rel}` (`make bench`: medians of one run on one geometry; the machine is shared, so compare ratios).",
        "",
        table(["quantity", "value"], [[k, j.get(v)] for k, v in keys]),
        "",
    ])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--root", default=str(pathlib.Path(__file__).resolve().parents[1]))
    ap.add_argument("--out", default="docs/measured-results.md")
    a = ap.parse_args()
    root = pathlib.Path(a.root)
    text = "\n".join([
        "# Measured results",
        "",
        "Generated by `make measured` (reports/measured_results.py) from the outputs named in each section; do not",
        "edit. The studies behind these figures, and the ones no target regenerates, are in",
        "[measurement-log.md](measurement-log.md).",
        "",
        paper_section(root, "out/paper-200/result.json", "The paper's scene (`make run`)"),
        paper_section(root, "out/paper-200-16/result.json", "The paper's resolution (`make paper`)"),
        validation_section(root, "validation/out/summary.json"),
        bench_section(root, "bench/out/lbm.json"),
    ])
    out = root / a.out
    out.write_text(text)
    print(f"wrote {out}")


if __name__ == "__main__":
    sys.exit(main())
