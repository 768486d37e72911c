#include "lbm/extrapolation.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

namespace qs::lbm {

StateExtrapolation::StateExtrapolation(int order) : k_(order) {
  if (order < 1 || order > 8) throw std::invalid_argument("extrapolation order must be in 1..8");
}

bool StateExtrapolation::add(const std::vector<double>& x) {
  if (!x_.empty() && x.size() != x_.front().size()) throw std::invalid_argument("extrapolation: states differ in size");
  if (ready()) x_.erase(x_.begin());  // keep the latest k + 2
  x_.push_back(x);
  return ready();
}

void StateExtrapolation::restore(std::vector<std::vector<double>> held) {
  if (int(held.size()) > k_ + 2) throw std::invalid_argument("extrapolation: more held states than the order allows");
  x_ = std::move(held);
}

namespace {
double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  const std::size_t n = a.size();
#pragma omp parallel for schedule(static) reduction(+ : s)
  for (std::size_t e = 0; e < n; ++e) s += a[e] * b[e];
  return s;
}
void axpy(double c, const std::vector<double>& x, std::vector<double>& y) {  // y += c x
  const std::size_t n = x.size();
#pragma omp parallel for schedule(static)
  for (std::size_t e = 0; e < n; ++e) y[e] += c * x[e];
}
}  // namespace

std::vector<double> StateExtrapolation::extrapolate() {
  if (!ready()) throw std::logic_error("extrapolation needs order + 2 states");
  const int m = k_ + 1;  // differences u_0 .. u_k
  const std::size_t n = x_.front().size();
  // In place: x_i <- u_i = x_{i+1} - x_i (i <= k), then U = Q R by modified Gram-Schmidt with one
  // reorthogonalization, Q over the u's: no copy of the state beyond those held, and the small
  // problem below has the condition of U, not of its Gram matrix (its square).
  for (int i = 0; i < m; ++i) {
    auto& u = x_[std::size_t(i)];
    const auto& next = x_[std::size_t(i + 1)];
#pragma omp parallel for schedule(static)
    for (std::size_t e = 0; e < n; ++e) u[e] = next[e] - u[e];
  }
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(m, m);
  std::vector<bool> live(std::size_t(m), false);
  for (int j = 0; j < m; ++j) {
    auto& u = x_[std::size_t(j)];
    const double norm0 = std::sqrt(dot(u, u));
    for (int pass = 0; pass < 2; ++pass)
      for (int i = 0; i < j; ++i) {
        if (!live[std::size_t(i)]) continue;
        const double c = dot(x_[std::size_t(i)], u);
        R(i, j) += c;
        axpy(-c, x_[std::size_t(i)], u);
      }
    const double norm = std::sqrt(dot(u, u));
    // dependent on the earlier columns to round-off: it adds no direction (its R entries stand)
    if (norm > 1e-13 * norm0 && norm > 0) {
      R(j, j) = norm;
      live[std::size_t(j)] = true;
      const double inv = 1.0 / norm;
#pragma omp parallel for schedule(static)
      for (std::size_t e = 0; e < n; ++e) u[e] *= inv;
    }
  }
  // min |U gamma| with sum gamma = 1, as least squares in the first k weights: gamma_k = 1 - sum c,
  // U gamma = u_k + sum c_i (u_i - u_k), i.e. min |R e_k + R M c| with M = [e_i - e_k].
  const int k = m - 1;
  gamma_.assign(std::size_t(m), 0.0);
  gamma_.back() = 1.0;
  residual_ratio_ = 1;
  const double uk = R.col(k).norm();
  if (uk > 0) {
    Eigen::MatrixXd B(m, k);
    for (int j = 0; j < k; ++j) B.col(j) = R.col(j) - R.col(k);
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(B);
    cod.setThreshold(1e-12);
    const Eigen::VectorXd c = cod.solve(Eigen::VectorXd(-R.col(k)));
    Eigen::VectorXd gm(m);
    gm.head(k) = c;
    gm[k] = 1.0 - c.sum();
    const double res = (R * gm).norm();
    if (gm.allFinite() && std::isfinite(res)) {
      for (int i = 0; i < m; ++i) gamma_[std::size_t(i)] = gm[i];
      residual_ratio_ = res / uk;
    }
  }
  // sum gamma_i x_{i+1}, the extrapolated state advanced by one window of the (affine) map:
  // x_{k+1} - sum_j G_j u_j with G_j = sum_{i<j} gamma_i, and U v = Q (R v).
  Eigen::VectorXd G = Eigen::VectorXd::Zero(m);
  for (int j = 1; j < m; ++j) G[j] = G[j - 1] + gamma_[std::size_t(j - 1)];
  const Eigen::VectorXd v = R * G;
  std::vector<double> out = std::move(x_.back());
  for (int i = 0; i < m; ++i)
    if (live[std::size_t(i)] && v[i] != 0) axpy(-v[i], x_[std::size_t(i)], out);
  x_.clear();
  return out;
}

}  // namespace qs::lbm
