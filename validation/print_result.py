#!/usr/bin/python3
"""Print a short human summary of a quicksand result.json (docs/results.md).

    /usr/bin/python3 validation/print_result.py out/paper-200/result.json

quick_condition: the critical gradients and porosities; flow: the key numbers of the geometry;
packing: porosity and coordination. Missing keys print as '-' (the summary never fails on a
partial file); exit status 1 only when the file cannot be read.
"""
import json
import sys


def fmt(v, spec=".4g"):
    if v is None:
        return "-"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, (int, float)):
        return format(v, spec)
    if isinstance(v, list):
        return "[" + ", ".join(fmt(x, spec) for x in v) + "]"
    return str(v)


def lines_quick(r):
    out = [
        ("critical gradient i_c (slice-line intersection)", fmt(r.get("critical_gradient"))),
        ("  spread over slices", fmt(r.get("critical_gradient_spread"))),
        ("  from zero crossings", fmt(r.get("critical_gradient_zero_crossing"))),
        ("  bottom slice (Terzaghi)", fmt(r.get("critical_gradient_terzaghi"))),
        ("  from grain motion", fmt(r.get("critical_gradient_motion"))),
        ("analytic (G_s - 1)(1 - n), lattice porosity", fmt(r.get("critical_gradient_analytic"))),
        ("analytic, geometric porosity", fmt(r.get("critical_gradient_analytic_geometric"))),
        ("relative difference simulated / analytic", fmt(r.get("relative_difference"))),
        ("porosity (lattice / geometric)",
         f"{fmt(r.get('porosity_lattice'))} / {fmt(r.get('porosity_geometric'))}"),
        ("sample length dL (m)", fmt(r.get("sample_length"))),
    ]
    smp = r.get("sample")
    if isinstance(smp, dict):
        surf = smp.get("surface") or {}
        what = {"bulk_equivalent": "the uniform sample at the bulk porosity holding every grain",
                "mean_surface": "the mean free surface", "highest_grain": "the top of the highest grain"}
        out += [("  dL is", what.get(smp.get("top"), str(smp.get("top")))),
                ("  bulk porosity", fmt(smp.get("bulk_porosity"))),
                ("  free surface mean / rms roughness (m)", f"{fmt(surf.get('mean'))} / {fmt(surf.get('rms'))}"),
                ("  top of the highest grain (m)", fmt(smp.get("grain_top"))),
                ("  grains' volume above dL", fmt(smp.get("solid_fraction_above")))]
    out += [("seepage force = weight: sample / every grain",
             f"{fmt(r.get('critical_gradient_force_balance'))} / {fmt(r.get('critical_gradient_assembly_balance'))}")]
    b = r.get("bulk_band")
    if isinstance(b, dict):
        out += [("bulk band (m) / its porosity", f"{fmt(b.get('z_min'))}-{fmt(b.get('z_max'))} / {fmt(b.get('porosity'))}"),
                ("  its hydraulic gradient / the mean gradient", fmt(b.get("gradient_ratio"))),
                ("  i_c in the band's gradient / band's analytic",
                 f"{fmt(b.get('critical_gradient_local'))} / {fmt(b.get('critical_gradient_analytic'))} "
                 f"({fmt(b.get('relative_difference'))})")]
    st = r.get("stages")
    if isinstance(st, list) and st:
        out.append(("stages (s)", ", ".join(f"{s.get('name')} {fmt(s.get('wall_time_s'), '.1f')}" for s in st)))
    lin = r.get("linearity_deviation")
    if isinstance(lin, dict):
        out.append(("linearity deviation (per grain / total)",
                    f"{fmt(lin.get('per_grain'))} / {fmt(lin.get('total'))}"))
    return out


def lines_flow(r):
    g = r.get("geometry") or {}
    lat = r.get("lattice") or {}
    out = [
        ("geometry", fmt(g.get("type"))),
        ("lattice", f"{fmt(lat.get('nx'))} x {fmt(lat.get('ny'))} x {fmt(lat.get('nz'))}, "
                    f"{fmt(lat.get('collision'))} tau {fmt(lat.get('tau'))}, {fmt(lat.get('solid_boundary'))}"),
        ("porosity (lattice) / solid fraction", f"{fmt(r.get('porosity'))} / {fmt(r.get('solid_fraction'))}"),
        ("superficial velocity (m/s)", fmt(r.get("superficial_velocity"))),
        ("permeability (m^2)", fmt(r.get("permeability"))),
    ]
    t = g.get("type")
    if t == "sphere_array":
        out.append(("drag K = F / (6 pi mu a U)", fmt(r.get("drag_K"))))
    if t in ("channel", "duct"):
        out.append(("flow rate / exact", f"{fmt(r.get('flow_rate'))} / {fmt(r.get('flow_rate_exact'))}"))
        out.append(("flow rate error", fmt(r.get("flow_rate_error"))))
        out.append(("profile L2 error", fmt(r.get("profile_l2_error"))))
    out += [
        ("force balance error", fmt(r.get("force_balance_error"))),
        ("steps / converged", f"{fmt(r.get('steps'))} / {fmt(r.get('converged'))}"),
        ("Mach / Reynolds", f"{fmt(r.get('mach'))} / {fmt(r.get('reynolds'))}"),
    ]
    return out


def lines_packing(r):
    band = r.get("porosity_band") or {}
    return [
        ("porosity", fmt(r.get("porosity"))),
        ("  band z (m)", f"[{fmt(band.get('z_min'))}, {fmt(band.get('z_max'))}] {fmt(band.get('rule'))}"),
        ("coordination", fmt(r.get("coordination"))),
        ("height (m)", fmt(r.get("height"))),
        ("unbalanced force ratio", fmt(r.get("unbalanced_force_ratio"))),
        ("steps", fmt(r.get("steps"))),
    ]


def main(argv):
    if len(argv) != 2:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    try:
        with open(argv[1]) as f:
            r = json.load(f)
    except (OSError, ValueError) as e:
        print(f"print_result: cannot read {argv[1]}: {e}", file=sys.stderr)
        return 1
    kind = r.get("kind")
    body = {"quick_condition": lines_quick, "flow": lines_flow, "packing": lines_packing}.get(kind)
    wall = f", wall time {r['wall_time_s']:.1f} s" if isinstance(r.get("wall_time_s"), (int, float)) else ""
    print(f"{fmt(r.get('name'))} ({fmt(kind)}), quicksand {fmt(r.get('version'))}{wall}")
    rows = body(r) if body else [("(unknown kind: no summary)", "")]
    width = max(len(k) for k, _ in rows)
    for k, v in rows:
        print(f"  {k:<{width}}  {v}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
