// steady_study: the convergence study of issue 14 (validation/steady_study.py drives it).
//
// One steady solve of one of two cases, with the per-object forces followed over time:
//   case=paper  the quick condition's fixed bed (coupling::bed_lattice, FixedBed, the body force
//               in the slab at the automatic reference gradient 2e-3 / (3 n_slab)) on a packing at
//               rest (spheres=FILE, the spheres.csv a quick_condition run writes), lx, ly, nodes
//               per d_min (nodes=8), 3 buffer layers;
//   case=sc     the simple cubic array of run_flow's sphere_array (solid fraction c=0.125,
//               nodes per diameter nodes=32, periodic, the body force of drive.pressure_drop
//               1e-4 Pa across the cell, d = 1 mm, water).
// Forces are in units of the drive: f_k = F_k / G (lattice units; F_k the whole force on object k,
// momentum exchange + G V_k, V_k its solid cells) and the flux q = nu sum u_z / (G cells): with
// TRT and a fixed Lambda these do not depend on tau, so runs at different tau compare directly.
//
// Every run samples the forces every `every`=10 steps (landing on every window's end) and feeds
// lbm::SteadyMonitor after every window (window=0: run_to_steady's automatic, twice the longest edge):
//   ref_out=FILE   stop when the window residual is below residual=1e-10 (and the monitor's
//                  estimate below ref_estimate, default no bound); write f_k and q to FILE.
//   ref=FILE       compare with that reference at every sample:
//                    total = |sum f - sum f_ref| / |sum f_ref|
//                    worst = max_k |f_k - f_ref,k| / mean_k |f_ref,k|      (vector norms)
//                    flux  = |q - q_ref| / |q_ref|
//                  and stop once total and worst are below until=1e-6, flux below until_flux
//                  (default: until) and both stop rules (window: residual < old_tol=1e-5;
//                  extrapolated: estimate < new_tol=1e-4) have fired.
//   residual=R     (without ref_out) stop once the window residual is below R and both rules fired.
//   record=FILE    the samples (kind 0) and the monitor's extrapolated (Aitken) forces at every
//                  window end (kind 1), binary: int64 step, kind, n; double q; double f[n][3];
//                  validation/steady_study.py reads it (record_steps: up to this step only).
//   trace=FILE     per window: residual, decay, the estimates, the errors (with ref), geometric.
//   summary=FILE   the steps at which the rules fired and, with ref, the steps to 1e-4.
//   fields_out=FILE  rho and u of every fluid node at the end (int32 i, j, k; double rho, u[3]).
// Other keys: max_steps=200000, tau=1, start=rest|darcy (uniform initial velocity: the
// Kozeny-Carman estimate k = d32^2 n^3 / (180 (1 - n)^2), interstitial k G / (nu n), times
// darcy_factor=1), keep_re=0|1 (paper: the drive times (nu / nu(tau = 1))^2, the Reynolds number
// of tau = 1, as run_quick_condition's automatic reference gradient does), rescale=N with
// rescale_every=S (sc: after each of the first N spans of S steps, default the window, scale the
// deviation from rest so that the total force matches the periodic force balance G x fluid nodes),
// extrapolate=K (run_to_steady's state extrapolation of order K until the extrapolated rule fires;
// max_extrapolations=50).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/units.hpp"
#include "coupling/fixed_bed.hpp"
#include "coupling/quick_condition.hpp"
#include "geometry/grid.hpp"
#include "io/spheres_csv.hpp"
#include "lbm/solver.hpp"
#include "lbm/steady.hpp"
#include "lbm/topology.hpp"

namespace {
using V3 = std::array<double, 3>;
using namespace qs;

double norm(const V3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

struct Args {
  std::map<std::string, std::string> kv;
  std::string get(const std::string& k, const std::string& d) const {
    auto it = kv.find(k);
    return it == kv.end() ? d : it->second;
  }
  double num(const std::string& k, double d) const { return std::stod(get(k, fmt::format("{:.17g}", d))); }
};

struct State {  // forces in units of the drive
  std::vector<V3> f;
  double q = 0;
};

struct Errors {
  double total = 0, worst = 0, flux = 0;
  double fw() const { return std::max(total, worst); }
};

Errors compare(const State& s, const State& ref) {
  Errors e;
  V3 t{}, tr{};
  double mean = 0;
  for (std::size_t k = 0; k < ref.f.size(); ++k) {
    for (int a = 0; a < 3; ++a) {
      t[a] += s.f[k][a];
      tr[a] += ref.f[k][a];
    }
    mean += norm(ref.f[k]);
    e.worst = std::max(e.worst, norm(sub(s.f[k], ref.f[k])));
  }
  mean /= double(ref.f.size());
  e.worst /= mean;
  e.total = norm(sub(t, tr)) / norm(tr);
  e.flux = std::abs(s.q - ref.q) / std::abs(ref.q);
  return e;
}

struct Case {
  std::unique_ptr<coupling::FixedBed> bed;
  std::unique_ptr<lbm::Topology> topo;
  std::unique_ptr<lbm::FlowSolver> own;
  lbm::FlowSolver* s = nullptr;
  const lbm::Topology* t = nullptr;
  double G = 0, nu = 0;
  std::vector<double> cells;  // solid cells per object
  double porosity = 0, d32 = 0;  // for the Kozeny-Carman start (d32 in nodes)
  std::string describe;
  State state() const {
    State st;
    const auto f = s->object_forces({});
    st.f.resize(cells.size());
    for (std::size_t k = 0; k < cells.size(); ++k) {
      st.f[k] = f[k].force;
      st.f[k][2] += G * cells[k];
      for (auto& x : st.f[k]) x /= G;
    }
    st.q = nu * s->moments().velocity_sum[2] / (G * double(t->cells()));
    return st;
  }
};

Case make_case(const Args& a, double tau) {
  Case c;
  const std::string kind = a.get("case", "paper");
  lbm::SchemeChoice schemes;  // trt, halfway bounce-back, Zou-He, double
  lbm::CollisionParams cp;
  cp.tau = tau;
  if (kind == "paper") {
    const auto rows = io::read_spheres_csv(a.get("spheres", "spheres.csv"));
    std::vector<geometry::Sphere> spheres;
    double d_min = 1e300, top = 0, d3 = 0, d2 = 0;
    for (const auto& r : rows) {
      spheres.push_back({Vec3(r.x, r.y, r.z), r.d / 2});
      d_min = std::min(d_min, r.d);
      top = std::max(top, r.z + r.d / 2);
      d3 += r.d * r.d * r.d;
      d2 += r.d * r.d;
    }
    const auto lat = coupling::bed_lattice(a.num("lx", 2.4e-3), a.num("ly", 2.4e-3), d_min, top, a.num("nodes", 8), 3);
    coupling::FixedBedSpec fb;
    fb.spheres = spheres;
    fb.grid = lat.grid;
    fb.slab_lo = lat.slab_lo;
    fb.slab_hi = lat.slab_hi;
    fb.schemes = schemes;
    fb.params = cp;
    c.bed = std::make_unique<coupling::FixedBed>(fb);
    c.s = &c.bed->solver();
    c.t = &c.bed->topology();
    const int n_slab = lat.slab_hi - lat.slab_lo;
    c.nu = c.bed->units().nu_lu();
    double G = 2e-3 / (3.0 * n_slab);  // run_quick_condition's automatic reference gradient
    if (a.num("keep_re", 0) != 0) G *= std::pow(c.nu * 6.0, 2);
    c.bed->set_gradient(c.bed->units().force_density_to_si(G));
    c.G = G;
    for (std::size_t k = 0; k < spheres.size(); ++k) c.cells.push_back(c.bed->grain_cells(k));
    c.porosity = c.bed->lattice_porosity(0.0, n_slab * lat.grid.dx);
    c.d32 = d3 / d2 / lat.grid.dx;
    c.describe = fmt::format("paper: {} x {} x {} lattice, {} fluid nodes, slab {} layers, porosity {:.4f}, d32 {:.2f} nodes",
                             lat.grid.nx, lat.grid.ny, lat.grid.nz, c.t->size(), n_slab, c.porosity, c.d32);
  } else if (kind == "sc") {
    const double frac = a.num("fraction", 0.125), d = 1e-3;
    const double L = d * std::cbrt(M_PI / (6 * frac));
    const int n = std::max(3, int(std::lround(a.num("nodes", 32) * L / d)));
    geometry::Grid g;
    g.dx = L / n;
    g.nx = g.ny = g.nz = n;
    std::vector<geometry::Sphere> spheres;
    for (const auto& x : geometry::array_centres("sc", L, Vec3::Zero())) spheres.push_back({x, d / 2});
    auto dom = coupling::sphere_domain(spheres, g, lbm::Face::periodic, lbm::Face::periodic, lbm::Face::periodic, false);
    c.topo = std::make_unique<lbm::Topology>(dom);
    c.own = lbm::make_solver(*c.topo, schemes, cp);
    c.s = c.own.get();
    c.t = c.topo.get();
    const Units u = Units::from_dx_tau(g.dx, tau, 1e-6, 1000);
    c.nu = u.nu_lu();
    c.G = u.pressure_to_lu(a.num("pressure_drop", 1e-4)) / n;
    c.s->set_body_force({0, 0, c.G});
    c.cells.push_back(double(c.t->cells() - c.t->size()));
    c.porosity = double(c.t->size()) / double(c.t->cells());
    c.d32 = d / g.dx;
    c.describe = fmt::format("sc c = {}: {}^3 lattice, {} fluid nodes, {:.2f} nodes per diameter", frac, n, c.t->size(), d / g.dx);
  } else {
    throw std::invalid_argument("case must be paper or sc");
  }
  return c;
}

void write_state(const std::string& path, const State& s, long steps, double residual) {
  std::ofstream o(path);
  o << fmt::format("# steps {} residual {:.3e}\nq,{:.17g}\n", steps, residual, s.q);
  for (const auto& f : s.f) o << fmt::format("{:.17g},{:.17g},{:.17g}\n", f[0], f[1], f[2]);
}

State read_state(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  State s;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line.rfind("q,", 0) == 0) {
      s.q = std::stod(line.substr(2));
      continue;
    }
    V3 f{};
    std::sscanf(line.c_str(), "%lf,%lf,%lf", &f[0], &f[1], &f[2]);
    s.f.push_back(f);
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    Args a;
    for (int i = 1; i < argc; ++i) {
      const std::string s = argv[i];
      const auto eq = s.find('=');
      if (eq == std::string::npos) throw std::invalid_argument("arguments are key=value: " + s);
      a.kv[s.substr(0, eq)] = s.substr(eq + 1);
    }
    const double tau = a.num("tau", 1.0);
    Case c = make_case(a, tau);
    const std::string start = a.get("start", "rest");
    if (start == "darcy") {
      const double n = c.porosity;
      const double k = c.d32 * c.d32 * n * n * n / (180 * (1 - n) * (1 - n));
      const double u = a.num("darcy_factor", 1.0) * k * c.G / (c.nu * n);
      c.s->initialize(1.0, 1.0, {0, 0, u});
      c.describe += fmt::format(", start u = {:.4g} lu (Kozeny-Carman k = {:.4g} nodes^2)", u, k);
    } else if (start != "rest") {
      throw std::invalid_argument("start must be rest or darcy");
    }
    const long max_steps = long(a.num("max_steps", 200000));
    const long every = long(a.num("every", 10));
    lbm::SteadyOptions so;
    so.rule = lbm::StopRule::extrapolated;
    so.tolerance = a.num("new_tol", 1e-4);
    const long window = a.num("window", 0) > 0 ? long(a.num("window", 0))
                                               : std::max<long>(50, 2L * std::max({c.t->nx(), c.t->ny(), c.t->nz()}));
    for (std::size_t k = 0; k < c.cells.size(); ++k) so.force_offset.push_back({0, 0, c.G * c.cells[k]});
    so.extrapolation_order = int(a.num("extrapolate", 0));
    so.max_extrapolations = int(a.num("max_extrapolations", so.max_extrapolations));
    so.extrapolation_every = int(a.num("extrapolate_every", 0));
    lbm::SteadyMonitor mon(so);
    mon.start(c.s->moments().velocity_sum, c.s->object_forces({}));
    lbm::SteadyExtrapolation exs(so);
    exs.start(*c.s);
    fmt::print("{}; tau {}, nu {:.5g}, G {:.4g} lu, window {}\n", c.describe, tau, c.nu, c.G, window);
    std::fflush(stdout);

    // One loop for both modes: samples every `every` steps (landing on every window's end), the
    // monitor after every window; the reference mode stops at the residual, a trial at max_steps
    // or (with ref) once it is close enough and both rules have fired.
    const bool ref_mode = a.kv.count("ref_out") > 0;
    const double target = a.num("residual", 1e-10);
    const double ref_estimate = a.num("ref_estimate", 1e300);  // and the monitor's estimate below this
    State ref;
    if (!ref_mode && a.kv.count("ref")) {
      ref = read_state(a.get("ref", ""));
      if (ref.f.size() != c.cells.size()) throw std::runtime_error("reference has another number of objects");
    }
    // scale_deviation to the force balance after each of the first `rescale` spans of rescale_every
    // steps (default: the window)
    const long rescale = long(a.num("rescale", 0));
    const long rescale_every = rescale > 0 ? long(a.num("rescale_every", double(window))) : 0;
    const long record_steps = long(a.num("record_steps", 1e12));
    const double until = a.num("until", 1e-6), until_flux = a.num("until_flux", until), old_tol = a.num("old_tol", 1e-5);
    std::ofstream trace(a.get("trace", "trace.csv"));
    trace << "step,residual,decay,est_total,est_object,est_velocity,est,total,worst,flux,x_total,x_worst,x_flux,geometric\n";
    std::ofstream rec;
    if (a.kv.count("record")) rec.open(a.get("record", ""), std::ios::binary);
    auto record = [&](long step, long kind, const State& st) {  // int64 step, kind, n; double q, f[n][3]
      if (!rec || step > record_steps) return;
      const int64_t h[3] = {step, kind, int64_t(st.f.size())};
      rec.write(reinterpret_cast<const char*>(h), sizeof h);
      rec.write(reinterpret_cast<const char*>(&st.q), sizeof st.q);
      rec.write(reinterpret_cast<const char*>(st.f.data()), std::streamsize(st.f.size() * sizeof(V3)));
    };
    long old_stop = -1, new_stop = -1;
    lbm::SteadyReport rep_old, rep_new;
    Errors e, e_old, e_new;
    long done = 0;
    std::vector<std::pair<long, Errors>> samples;
    record(0, 0, c.state());
    while (done < max_steps) {
      long n = std::min(every, window - done % window);
      if (rescale_every > 0 && done < rescale * rescale_every) n = std::min(n, rescale_every - done % rescale_every);
      c.s->step(n);
      done += n;
      if (rescale_every > 0 && done % rescale_every == 0 && done <= rescale * rescale_every) {
        // the amplitude of the slow mode from the force balance: sum F_ME = G x fluid nodes (periodic)
        double fz = 0;
        for (const auto& x : c.s->object_forces({})) fz += x.force[2];
        if (fz != 0) c.s->scale_deviation(c.G * double(c.t->size()) / fz);
      }
      const State st = c.state();
      record(done, 0, st);
      if (!ref.f.empty()) {
        e = compare(st, ref);
        samples.push_back({done, e});
      }
      if (done % window != 0) continue;
      const bool met = mon.update(c.s->moments().velocity_sum, c.s->object_forces({}));
      const lbm::SteadyReport r = mon.report();
      // as run_to_steady: extrapolate until the stop rule has fired (then the plain iteration goes on)
      if (!met && new_stop < 0 && exs.after_window(*c.s, mon)) {
        const Errors jump = compare(c.state(), st), after = ref.f.empty() ? Errors{} : compare(c.state(), ref);
        fmt::print("  step {:>7}  extrapolation {} (residual ratio {:.3e}): jump total {:.2e} worst {:.2e} flux {:.2e}; "
                   "error before {:.2e} after {:.2e}; monitor estimate before {:.2e}\n",
                   done, exs.applied(), exs.last_residual_ratio(), jump.total, jump.worst, jump.flux, e.fw(), after.fw(),
                   r.error_estimate);
      }
      State x;
      const auto xf = mon.extrapolated_forces();
      for (std::size_t k = 0; k < c.cells.size(); ++k) {
        x.f.push_back(xf[k]);
        for (auto& v : x.f.back()) v /= c.G;
      }
      x.q = c.nu * mon.extrapolated_velocity_sum()[2] / (c.G * double(c.t->cells()));
      record(done, 1, x);
      const Errors xe = ref.f.empty() ? Errors{} : compare(x, ref);
      trace << fmt::format("{},{:.6e},{:.6f},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:d}\n", done,
                           r.residual, r.decay_rate, r.total_force_error, r.object_force_error, r.velocity_error,
                           r.error_estimate, e.total, e.worst, e.flux, xe.total, xe.worst, xe.flux, int(r.geometric));
      trace.flush();
      if (old_stop < 0 && r.residual < old_tol) {
        old_stop = done;
        e_old = e;
        rep_old = r;
      }
      if (new_stop < 0 && met) {
        new_stop = done;
        e_new = e;
        rep_new = r;
      }
      if ((done / window) % 20 == 0)
        fmt::print("  step {:>7}  residual {:.3e}  r {:.5f}  estimate {:.3e}\n", done, r.residual, r.decay_rate, r.error_estimate);
      std::fflush(stdout);
      if (ref_mode && r.residual < target && r.error_estimate < ref_estimate) break;
      if (!ref_mode && a.kv.count("residual") && r.residual < target && old_stop >= 0 && new_stop >= 0) break;
      if (!ref_mode && !ref.f.empty() && e.fw() < until && e.flux < until_flux && old_stop >= 0 && new_stop >= 0) break;
    }
    const auto& rf = mon.report();
    if (a.kv.count("fields_out")) {  // i j k rho ux uy uz per fluid node, binary: int32 x 3, double x 4
      std::vector<double> rho, u;
      c.s->fields(rho, u);
      std::ofstream fo(a.get("fields_out", ""), std::ios::binary);
      for (std::size_t n = 0; n < rho.size(); ++n) {
        const auto& x = c.t->coord(n);
        fo.write(reinterpret_cast<const char*>(x.data()), 3 * sizeof(int32_t));
        const double v[4] = {rho[n], u[3 * n], u[3 * n + 1], u[3 * n + 2]};
        fo.write(reinterpret_cast<const char*>(v), sizeof v);
      }
    }
    if (ref_mode) {
      write_state(a.get("ref_out", ""), c.state(), done, rf.residual);
      fmt::print("reference: {} steps, residual {:.3e}, decay {:.6f} per window, estimate {:.3e}\n", done, rf.residual,
                 rf.decay_rate, rf.error_estimate);
    }
    // the step of the first sample after the last one at or above tol (0: none was; -1: the last was)
    auto steps_to = [](const std::vector<std::pair<long, Errors>>& v, double tol, bool flux) {
      std::size_t last = v.size();
      for (std::size_t i = 0; i < v.size(); ++i)
        if ((flux ? v[i].second.flux : v[i].second.fw()) >= tol) last = i;
      if (last == v.size()) return 0L;
      return last + 1 < v.size() ? v[last + 1].first : -1L;
    };
    std::ofstream sum(a.get("summary", "summary.json"));
    const auto jn = [](double x) { return std::isfinite(x) ? fmt::format("{:.4e}", x) : std::string("null"); };
    sum << "{\n" << fmt::format("  \"case\": \"{}\", \"tau\": {}, \"start\": \"{}\", \"nu\": {:.8g}, \"G\": {:.8g}, \"window\": {},\n",
                                a.get("case", "paper"), tau, start, c.nu, c.G, window);
    sum << fmt::format("  \"extrapolations\": {},\n", exs.applied());
    sum << fmt::format("  \"steps_run\": {}, \"final_residual\": {}, \"final_estimate\": {},\n", done, jn(rf.residual),
                       jn(rf.error_estimate));
    if (!samples.empty())
      sum << fmt::format("  \"steps_fw_1e-04\": {}, \"steps_flux_1e-04\": {}, \"final_fw\": {:.4e}, \"final_flux\": {:.4e},\n",
                         steps_to(samples, 1e-4, false), steps_to(samples, 1e-4, true), e.fw(), e.flux);
    sum << fmt::format("  \"old_tol\": {:.1e}, \"old_stop\": {}, \"old_fw\": {}, \"old_estimate\": {},\n", old_tol,
                       old_stop, jn(e_old.fw()), jn(rep_old.error_estimate));
    sum << fmt::format("  \"new_tol\": {:.1e}, \"new_stop\": {}, \"new_fw\": {}, \"new_estimate\": {}, \"new_decay\": {}\n}}\n",
                       so.tolerance, new_stop, jn(e_new.fw()), jn(rep_new.error_estimate), jn(rep_new.decay_rate));
    fmt::print("{} steps run; old rule at {}, new rule at {} (estimate {:.2e})", done, old_stop, new_stop, rep_new.error_estimate);
    if (!samples.empty())
      fmt::print("; to 1e-4: fw {} flux {}; error at the old stop {:.2e}, at the new {:.2e}", steps_to(samples, 1e-4, false),
                 steps_to(samples, 1e-4, true), e_old.fw(), e_new.fw());
    fmt::print("\n");
    return ref_mode && rf.residual >= target ? 1 : 0;
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "steady_study: %s\n", ex.what());
    return 2;
  }
}
