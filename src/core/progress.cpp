#include "core/progress.hpp"

#include <algorithm>
#include <fstream>
#include <mutex>
#include <sstream>

namespace qs {
namespace {
std::mutex& warnings_mutex() {
  static std::mutex m;
  return m;
}
std::vector<std::string>& warning_list() {
  static std::vector<std::string> w;
  return w;
}
struct Sink {
  ProgressSink fn;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
};
Sink& sink() {
  static Sink s;
  return s;
}
}  // namespace

double log_fraction(double first, double now, double target) {
  if (!(now > target)) return 1.0;
  if (!(first > target) || !(now > 0)) return 0.0;
  return std::clamp(std::log(first / now) / std::log(first / target), 0.0, 1.0);
}

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  if (s < 90) return fmt::format("{:.0f} s", s);
  if (s < 5400) return fmt::format("{:.1f} min", s / 60);
  return fmt::format("{:.1f} h", s / 3600);
}

void Progress::set_sink(ProgressSink fn) {
  sink().fn = std::move(fn);
  sink().t0 = std::chrono::steady_clock::now();
}

void Progress::status(std::string_view stage, const ProgressStatus& s, bool always,
                      const std::function<std::string()>& text) {
  const auto now = std::chrono::steady_clock::now();
  auto it = stages_.find(stage);
  const bool first = it == stages_.end();
  if (first) {
    it = stages_.emplace(std::string(stage), StageState{}).first;
    it->second.t0 = it->second.last = now;
    it->second.step0 = s.step;
  }
  StageState& st = it->second;
  double f = std::isfinite(s.fraction) ? std::clamp(s.fraction, 0.0, 1.0) : st.fraction;
  f = std::max(f, st.fraction);
  if (first) st.f0 = f;
  st.fraction = f;
  const bool finishing = f >= 1.0 && !st.finished;
  const double since_last = std::chrono::duration<double>(now - st.last).count();
  if (!(always || first || finishing || since_last >= min_interval_)) return;
  if (!sink().fn && quiet_ && !always) return;
  st.last = now;
  st.finished = st.finished || f >= 1.0;
  // ETA: the steps still to come at the stage's own rate, else the fraction's.
  const double elapsed = std::chrono::duration<double>(now - st.t0).count();
  double eta = std::numeric_limits<double>::quiet_NaN();
  if (f >= 1.0)
    eta = 0;
  else if (std::isfinite(s.steps_left) && s.step > st.step0)
    eta = s.steps_left * elapsed / double(s.step - st.step0);
  else if (f > st.f0)
    eta = elapsed * (1 - f) / (f - st.f0);
  std::string line = text();
  line += fmt::format("  [{}{:.0f} %, ETA {}]", s.target.empty() ? "" : "target " + s.target + ", ", 100 * f,
                      format_duration(eta));
  if (always) record_progress_line(line);
  if (!quiet_) std::fputs((line + "\n").c_str(), stderr);
  if (sink().fn) {
    ProgressEvent e;
    e.stage = std::string(stage);
    e.step = s.step;
    e.fraction = f;
    e.eta_s = eta;
    e.time_s = std::chrono::duration<double>(now - sink().t0).count();
    e.target = s.target;
    e.line = std::move(line);
    e.values = s.values;
    sink().fn(e);
  }
}

void Progress::record_warning(const std::string& m) {
  std::lock_guard<std::mutex> lock(warnings_mutex());
  warning_list().push_back(m);
}

std::vector<std::string> Progress::warnings() {
  std::lock_guard<std::mutex> lock(warnings_mutex());
  return warning_list();
}

void Progress::clear_warnings() {
  std::lock_guard<std::mutex> lock(warnings_mutex());
  warning_list().clear();
}

double peak_memory_mib() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmHWM:", 0) == 0) {
      std::istringstream ss(line.substr(6));
      double kb = 0;
      ss >> kb;
      return kb / 1024.0;
    }
  }
  return 0.0;
}
}  // namespace qs
