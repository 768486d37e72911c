#pragma once
// Progress lines on stderr for long stages; silenced by --quiet. Rate-limited so that a tight
// loop can call it every iteration. A long stage's tick also carries where it stands (target,
// estimated fraction done, ETA): printed on its line, and handed as an event to the process-wide
// sink (`--log-json`, app/run_scene.cpp), quiet or not.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/interrupt.hpp"

namespace qs {

// Where a long stage stands, as its caller estimates it.
struct ProgressStatus {
  long long step = 0;
  double fraction = std::numeric_limits<double>::quiet_NaN();    // estimated done, [0, 1]; NaN: unknown
  double steps_left = std::numeric_limits<double>::quiet_NaN();  // estimated; NaN: the ETA from the fraction
  std::string target;                                            // what the stage aims at, as printed
  std::vector<std::pair<std::string, double>> values;            // the numbers on the line
};

// One printed tick of a stage, as `--log-json` writes it.
struct ProgressEvent {
  std::string stage;
  long long step = 0;
  double fraction = std::numeric_limits<double>::quiet_NaN();  // non-decreasing within a stage
  double eta_s = std::numeric_limits<double>::quiet_NaN();     // NaN: unknown
  double time_s = 0;  // since the sink was installed
  std::string target, line;
  std::vector<std::pair<std::string, double>> values;
};
using ProgressSink = std::function<void(const ProgressEvent&)>;

// Fraction of the way from `first` down to `target` on a log scale (a residual that decays
// geometrically crosses it at a constant rate): 0 at first, 1 at or below target.
double log_fraction(double first, double now, double target);
// "12 s", "3.4 min", "1.2 h"; "?" when unknown.
std::string format_duration(double s);

class Progress {
 public:
  explicit Progress(bool quiet, double min_interval_s = 1.0) : quiet_(quiet), min_interval_(min_interval_s) {}
  bool quiet() const { return quiet_; }
  // Always printed (unless quiet).
  template <class... A>
  void line(fmt::format_string<A...> f, A&&... a) const {
    throw_if_interrupted();
    std::string s = fmt::format(f, std::forward<A>(a)...);
    record_progress_line(s);
    if (quiet_) return;
    std::fputs((s + "\n").c_str(), stderr);
  }
  // A long stage's tick: printed (and sent to the sink) at its first call, once the fraction
  // reaches 1, and otherwise at most once per min_interval seconds. The line gets the target,
  // the fraction and the ETA appended. The fraction never goes back within a stage (an estimate
  // that falls, as a residual that rises for a while, keeps the best so far).
  template <class... A>
  void tick(std::string_view stage, const ProgressStatus& s, fmt::format_string<A...> f, A&&... a) {
    throw_if_interrupted();  // the long loops' one place between sweeps
    status(stage, s, false, [&] { return fmt::format(f, std::forward<A>(a)...); });
  }
  // The same, always printed and kept like line() (a ramp's step: the record of an interrupted run).
  template <class... A>
  void step(std::string_view stage, const ProgressStatus& s, fmt::format_string<A...> f, A&&... a) {
    throw_if_interrupted();
    status(stage, s, true, [&] { return fmt::format(f, std::forward<A>(a)...); });
  }
  // A warning is printed even when quiet: it changes what the user should trust. It is also
  // kept (process-wide) so that result.json can list every warning of its run.
  template <class... A>
  static void warn(fmt::format_string<A...> f, A&&... a) {
    const std::string m = fmt::format(f, std::forward<A>(a)...);
    record_warning(m);
    std::fputs(("warning: " + m + "\n").c_str(), stderr);
  }
  // The warnings printed since the last clear_warnings() (a run clears them when it starts).
  static std::vector<std::string> warnings();
  static void clear_warnings();
  // Where every Progress sends its stage ticks (one at a time; empty: nowhere). Resets time_s.
  static void set_sink(ProgressSink sink);

 private:
  struct StageState {
    std::chrono::steady_clock::time_point t0, last;
    long long step0 = 0;
    double f0 = 0, fraction = 0;
    bool finished = false;
  };
  void status(std::string_view stage, const ProgressStatus& s, bool always, const std::function<std::string()>& text);
  static void record_warning(const std::string& m);
  bool quiet_;
  double min_interval_;
  std::map<std::string, StageState, std::less<>> stages_;
};

class Stopwatch {
 public:
  Stopwatch() : t0_(std::chrono::steady_clock::now()) {}
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }

 private:
  std::chrono::steady_clock::time_point t0_;
};

// Peak resident memory of this process, MiB (from /proc/self/status VmHWM).
double peak_memory_mib();

}  // namespace qs
