#include "core/interrupt.hpp"

#include <atomic>
#include <csignal>
#include <mutex>

namespace qs {

namespace {
std::atomic<int> g_signal{0};
std::mutex g_lines_mutex;
std::vector<std::string> g_lines;
extern "C" void on_signal(int s) { g_signal.store(s, std::memory_order_relaxed); }
}  // namespace

Interrupted::Interrupted(int signal)
    : std::runtime_error(signal == SIGTERM ? "terminated (SIGTERM)" : "interrupted (SIGINT)"), signal_(signal) {}

const char* Interrupted::signal_name() const { return signal_ == SIGTERM ? "SIGTERM" : "SIGINT"; }

void install_interrupt_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

void throw_if_interrupted() {
  if (const int s = g_signal.load(std::memory_order_relaxed)) throw Interrupted(s);
}

void raise_interrupt_flag(int signal) { g_signal.store(signal, std::memory_order_relaxed); }

void record_progress_line(const std::string& line) {
  const std::lock_guard<std::mutex> lock(g_lines_mutex);
  g_lines.push_back(line);
}

const std::vector<std::string>& progress_lines() { return g_lines; }

}  // namespace qs
