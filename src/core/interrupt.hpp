#pragma once
// SIGINT and SIGTERM end a run cleanly: the handler only sets a flag; the long loops see it at
// their next progress tick (between sweeps, never inside a parallel region) and throw
// Interrupted, which the driver turns into a result.json marked incomplete and exit 128 + signal.
#include <stdexcept>
#include <string>
#include <vector>

namespace qs {

class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal);
  int signal() const { return signal_; }
  const char* signal_name() const;  // "SIGINT", "SIGTERM"

 private:
  int signal_;
};

// The command line installs them; a library caller (the Python module) keeps its own.
void install_interrupt_handlers();
// Throws Interrupted once a signal has arrived (a no-op otherwise: one relaxed atomic load).
void throw_if_interrupted();
// For tests: as if the signal had arrived (0 clears).
void raise_interrupt_flag(int signal);

// What a run has printed with Progress::line (quiet or not): the partial result's record of what
// was done.
void record_progress_line(const std::string& line);
const std::vector<std::string>& progress_lines();

}  // namespace qs
