#pragma once
// Progress lines on stderr for long stages; silenced by --quiet. Rate-limited so that a tight
// loop can call it every iteration.
#include <chrono>
#include <cstdio>
#include <fmt/format.h>
#include <string>
#include <vector>

#include "core/interrupt.hpp"

namespace qs {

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
  // Printed at most once per min_interval seconds.
  template <class... A>
  void tick(fmt::format_string<A...> f, A&&... a) {
    throw_if_interrupted();  // the long loops' one place between sweeps
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_).count() < min_interval_) return;
    last_ = now;
    std::fputs((fmt::format(f, std::forward<A>(a)...) + "\n").c_str(), stderr);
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

 private:
  static void record_warning(const std::string& m);
  bool quiet_;
  double min_interval_;
  std::chrono::steady_clock::time_point last_{};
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
