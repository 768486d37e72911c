#include "app/checkpoint.hpp"

#include <cstdint>
#include <fstream>
#include <type_traits>

#include <fmt/format.h>

#include "core/error.hpp"

namespace qs::app {

namespace {

constexpr char kMagic[8] = {'Q', 'S', 'C', 'H', 'K', '0', '0', '4'};  // 002: deposition_converged; 003: extrapolation; 004: settled_decay

// Raw native-endian values: a checkpoint is resumed by the same build on the same machine.
struct Out {
  std::ofstream f;
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    f.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    pod(std::uint64_t(v.size()));
    f.write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.size() * sizeof(T)));
  }
  void str(const std::string& s) {
    pod(std::uint64_t(s.size()));
    f.write(s.data(), std::streamsize(s.size()));
  }
};

struct In {
  std::ifstream f;
  std::string where;
  void check() const {
    if (!f) throw InputError(fmt::format("{}: truncated or unreadable checkpoint; run without --resume", where));
  }
  template <class T>
  T pod() {
    T v{};
    f.read(reinterpret_cast<char*>(&v), sizeof(T));
    check();
    return v;
  }
  template <class T>
  std::vector<T> vec() {
    const auto n = pod<std::uint64_t>();
    if (n > (std::uint64_t(1) << 36)) throw InputError(fmt::format("{}: corrupt checkpoint (a {}-entry array)", where, n));
    std::vector<T> v(n);
    f.read(reinterpret_cast<char*>(v.data()), std::streamsize(n * sizeof(T)));
    check();
    return v;
  }
  std::string str() {
    const auto v = vec<char>();
    return {v.begin(), v.end()};
  }
};

void write_report(Out& o, const lbm::SteadyReport& r) {
  o.pod(r.steps);
  o.pod(r.converged);
  o.pod(r.residual);
  o.pod(r.velocity_residual);
  o.pod(r.force_residual);
  o.pod(r.window);
  o.pod(r.geometric);
  o.pod(r.decay_rate);
  o.pod(r.error_estimate);
  o.pod(r.total_force_error);
  o.pod(r.object_force_error);
  o.pod(r.velocity_error);
}

lbm::SteadyReport read_report(In& in) {
  lbm::SteadyReport r;
  r.steps = in.pod<long>();
  r.converged = in.pod<bool>();
  r.residual = in.pod<double>();
  r.velocity_residual = in.pod<double>();
  r.force_residual = in.pod<double>();
  r.window = in.pod<long>();
  r.geometric = in.pod<bool>();
  r.decay_rate = in.pod<double>();
  r.error_estimate = in.pod<double>();
  r.total_force_error = in.pod<double>();
  r.object_force_error = in.pod<double>();
  r.velocity_error = in.pod<double>();
  return r;
}

}  // namespace

std::filesystem::path checkpoint_path(const std::filesystem::path& out_dir) { return out_dir / "checkpoint.bin"; }

void write_checkpoint(const std::filesystem::path& out_dir, const QuickCheckpoint& c) {
  const auto path = checkpoint_path(out_dir), tmp = out_dir / "checkpoint.bin.part";
  {
    Out o{std::ofstream(tmp, std::ios::binary | std::ios::trunc)};
    if (!o.f) throw std::runtime_error(fmt::format("{}: cannot write the checkpoint", tmp.string()));
    o.f.write(kMagic, sizeof kMagic);
    o.str(c.scene_digest);
    o.vec(c.x);
    o.vec(c.y);
    o.vec(c.z);
    o.vec(c.d);
    o.pod(c.deposition_wall_s);
    o.pod(c.deposition_converged);
    o.pod(c.reference.has_value());
    if (c.reference) {
      const auto& r = *c.reference;
      o.vec(r.populations);
      o.pod(r.solver_steps);
      o.pod(r.done);
      const auto& m = r.monitor;
      write_report(o, m.report);
      o.pod(m.u_prev);
      o.pod(m.du_prev);
      o.pod(m.ratios);
      o.vec(m.f_prev);
      o.vec(m.df_prev);
      o.pod(m.tail);
      o.pod(m.windows);
      o.pod(r.extrapolations);
      o.pod(r.extrapolation_windows);
      o.pod(r.settled_decay);
      o.pod(std::uint64_t(r.extrapolation_states.size()));
      for (const auto& x : r.extrapolation_states) o.vec(x);
    }
    if (!o.f) throw std::runtime_error(fmt::format("{}: writing the checkpoint failed (disk full?)", tmp.string()));
  }
  std::filesystem::rename(tmp, path);
}

QuickCheckpoint read_checkpoint(const std::filesystem::path& out_dir) {
  const auto path = checkpoint_path(out_dir);
  if (!std::filesystem::exists(path))
    throw InputError(fmt::format("--resume: no checkpoint in {} (an interrupted quick condition leaves {}); run "
                                 "without --resume",
                                 out_dir.string(), path.filename().string()));
  In in{std::ifstream(path, std::ios::binary), path.string()};
  char magic[sizeof kMagic];
  in.f.read(magic, sizeof magic);
  in.check();
  if (!std::equal(magic, magic + sizeof magic, kMagic))
    throw InputError(fmt::format("{}: not a checkpoint of this version of quicksand; run without --resume", path.string()));
  QuickCheckpoint c;
  c.scene_digest = in.str();
  c.x = in.vec<double>();
  c.y = in.vec<double>();
  c.z = in.vec<double>();
  c.d = in.vec<double>();
  c.deposition_wall_s = in.pod<double>();
  c.deposition_converged = in.pod<std::int8_t>();
  if (in.pod<bool>()) {
    lbm::SteadyCheckpoint r;
    r.populations = in.vec<double>();
    r.solver_steps = in.pod<long>();
    r.done = in.pod<long>();
    auto& m = r.monitor;
    m.report = read_report(in);
    m.u_prev = in.pod<std::array<double, 3>>();
    m.du_prev = in.pod<std::array<double, 3>>();
    m.ratios = in.pod<std::array<double, 3>>();
    m.f_prev = in.vec<std::array<double, 3>>();
    m.df_prev = in.vec<std::array<double, 3>>();
    m.tail = in.pod<double>();
    m.windows = in.pod<int>();
    r.extrapolations = in.pod<int>();
    r.extrapolation_windows = in.pod<int>();
    r.settled_decay = in.pod<double>();
    const auto held = in.pod<std::uint64_t>();
    if (held > 9) throw InputError(fmt::format("{}: corrupt checkpoint ({} extrapolation states)", path.string(), held));
    for (std::uint64_t i = 0; i < held; ++i) r.extrapolation_states.push_back(in.vec<double>());
    c.reference = std::move(r);
  }
  if (c.x.size() != c.d.size() || c.y.size() != c.d.size() || c.z.size() != c.d.size())
    throw InputError(fmt::format("{}: corrupt checkpoint (grain arrays of different lengths)", path.string()));
  return c;
}

}  // namespace qs::app
