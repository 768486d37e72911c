#include <fmt/format.h>
#include <omp.h>

#include "app/drivers.hpp"
#include "qs_build_info.hpp"  // generated at build time (cmake/build_info.cmake)

namespace qs::app {

std::string version() { return QS_VERSION; }

std::string commit() { return QS_COMMIT; }

int threads() { return omp_get_max_threads(); }

std::string build_info() {
  // Both precisions are compiled into every build (lattice.precision picks one per run).
  return fmt::format("{}\ncommit {}\nbuild {} ({}), native tuning {} (QS_NATIVE)\nOpenMP threads {} (OMP_NUM_THREADS)\n"
                     "precisions double, float (lattice.precision; populations stored as f - w rho0)",
                     QS_VERSION, QS_COMMIT, QS_BUILD_TYPE, QS_COMPILER, QS_NATIVE ? "on (-march=native)" : "off (portable)",
                     omp_get_max_threads());
}

}  // namespace qs::app
