#pragma once
// How far a relaxation is, for its progress line: each of the unbalanced-force and kinetic ratios
// on a log scale from its first finite value to its tolerance (the slower of the two counts), or
// the steps over max_steps, whichever is further.
#include <cmath>
#include <fmt/format.h>

#include "core/progress.hpp"
#include "dem/simulation.hpp"

namespace qs::dem {

class RelaxProgress {
 public:
  explicit RelaxProgress(const RelaxCriteria& c) : c_(c) {}
  // done: the relaxation has returned (converged, creeping or at max_steps): fraction 1.
  ProgressStatus status(long long steps, const Equilibrium& e, bool done = false) {
    const double u = e.unbalanced_force_ratio, k = e.kinetic_ratio;
    if (!(first_u_ > 0) && std::isfinite(u) && u > 0) first_u_ = u;
    if (!(first_k_ > 0) && std::isfinite(k) && k > 0) first_k_ = k;
    const double fu = std::isfinite(u) ? log_fraction(first_u_, u, c_.unbalanced_force_ratio) : 0.0;
    const double fk = std::isfinite(k) ? log_fraction(first_k_, k, c_.kinetic_ratio) : 0.0;
    double f = std::max(std::min(fu, fk), c_.max_steps > 0 ? double(steps) / double(c_.max_steps) : 0.0);
    if (done) f = 1;
    return {steps, f, std::numeric_limits<double>::quiet_NaN(),
            fmt::format("unbalanced {:g}, kinetic {:g}", c_.unbalanced_force_ratio, c_.kinetic_ratio),
            {{"unbalanced", std::isfinite(u) ? u : std::numeric_limits<double>::quiet_NaN()},
             {"kinetic", k},
             {"contacts", double(e.contacts)}}};
  }

 private:
  RelaxCriteria c_;
  double first_u_ = 0, first_k_ = 0;
};

}  // namespace qs::dem
