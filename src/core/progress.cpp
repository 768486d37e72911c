#include "core/progress.hpp"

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
}  // namespace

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
