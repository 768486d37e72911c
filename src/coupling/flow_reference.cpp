#include "coupling/flow_reference.hpp"

#include <cmath>

namespace qs::coupling {

namespace {
// Terms of the duct series: they fall as 1/n^5 (flow rate) and 1/n^3 (velocity); 100 odd terms
// leave < 1e-8 of either.
constexpr int kSeriesEnd = 200;
}  // namespace

double channel_velocity(double G, double mu, double w, double x) { return G / (2 * mu) * x * (w - x); }

double channel_flow_rate(double G, double mu, double w) { return G * w * w * w / (12 * mu); }

double duct_flow_rate(double G, double mu, double s) {
  const double a = s / 2;
  double sum = 0;
  for (int n = 1; n < kSeriesEnd; n += 2) sum += std::tanh(n * M_PI / 2) / std::pow(n, 5);
  return 4 * G * std::pow(a, 4) / (3 * mu) * (1 - 192 / std::pow(M_PI, 5) * sum);
}

double duct_midline_velocity(double G, double mu, double s, double x) {
  const double a = s / 2, X = x - a;
  double sum = 0;
  for (int n = 1; n < kSeriesEnd; n += 2)
    sum += std::pow(-1.0, (n - 1) / 2) * (1 - 1 / std::cosh(n * M_PI / 2)) * std::cos(n * M_PI * X / (2 * a)) / std::pow(n, 3);
  return 16 * G * a * a / (mu * std::pow(M_PI, 3)) * sum;
}

double pipe_flow_rate(double G, double mu, double R) { return M_PI * G * R * R * R * R / (8 * mu); }

double drag_coefficient_K(double force_per_sphere, double mu, double radius, double superficial_velocity) {
  return force_per_sphere / (6 * M_PI * mu * radius * superficial_velocity);
}

}  // namespace qs::coupling
