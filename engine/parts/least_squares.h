// A small, deterministic Levenberg–Marquardt solver, with a forward-difference or a given
// Jacobian, for the geometric refinement of quadric and circle fits (a few parameters, up
// to a few thousand residuals).
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>

namespace fclass {

namespace detail {

/// The damped Gauss–Newton iteration shared by the solvers below. `jacobian(x, r, J)`
/// fills J (m × n) at x, whose residuals r are already known. With kJoint,
/// `residuals(x, r, J)` fills J along with r at every x it is given, and `jacobian` is
/// not called: an accepted step's Jacobian is the one its trial computed.
template <bool kJoint, class F, class G>
Eigen::VectorXd levenbergMarquardtWith(F residuals, G jacobian, Eigen::VectorXd x, int m,
                                       int max_iterations, double* final_rms,
                                       double min_relative_gain) {
  const int n = static_cast<int>(x.size());
  Eigen::VectorXd r(m), r_try(m);
  Eigen::MatrixXd J(m, n), J_try(kJoint ? m : 0, kJoint ? n : 0);
  auto evaluate = [&](const Eigen::VectorXd& at, Eigen::VectorXd& r_at, Eigen::MatrixXd& J_at) {
    if constexpr (kJoint) {
      return residuals(at, r_at, J_at);
    } else {
      (void)J_at;
      return residuals(at, r_at);
    }
  };
  if (!evaluate(x, r, J)) {
    if (final_rms) *final_rms = INFINITY;
    return x;
  }
  double cost = r.squaredNorm();
  double lambda = 1e-3;
  for (int it = 0; it < max_iterations; ++it) {
    if constexpr (!kJoint) jacobian(x, r, J);
    // Jᵀ J from column dot products (contiguous, vectorized): for n ≤ 10 columns much
    // cheaper than a general matrix product.
    Eigen::MatrixXd JtJ(n, n);
    for (int a = 0; a < n; ++a)
      for (int b = a; b < n; ++b) JtJ(a, b) = JtJ(b, a) = J.col(a).dot(J.col(b));
    Eigen::VectorXd g(n);
    for (int a = 0; a < n; ++a) g[a] = J.col(a).dot(r);
    bool improved = false;
    for (int tries = 0; tries < 10 && !improved; ++tries) {
      Eigen::MatrixXd A = JtJ;
      A.diagonal() += lambda * (JtJ.diagonal().array() + 1e-12).matrix();
      const Eigen::VectorXd dx = A.ldlt().solve(-g);
      const Eigen::VectorXd x_try = x + dx;
      if (!dx.allFinite() || !evaluate(x_try, r_try, J_try)) {
        lambda *= 4;
        continue;
      }
      const double cost_try = r_try.squaredNorm();
      if (cost_try < cost) {
        const double gain = cost - cost_try;
        x = x_try;
        r.swap(r_try);
        if constexpr (kJoint) J.swap(J_try);
        cost = cost_try;
        lambda = std::max(lambda / 3, 1e-9);
        improved = true;
        if (gain < min_relative_gain * (cost + 1e-30)) it = max_iterations;
      } else {
        lambda *= 4;
      }
    }
    if (!improved) break;
  }
  if (final_rms) *final_rms = std::sqrt(cost / std::max(1, m));
  return x;
}

}  // namespace detail

/// Minimises Σ r_i(x)² from the start `x`. `residuals(x, r)` fills `r` (size m) and may
/// return false for an invalid parameter vector (the step is then rejected).
/// Stops after `max_iterations`, when no step lowers the cost, or when an accepted step
/// lowers it by less than one part in a million (the fits' residuals are metres of
/// sensor noise; a smaller gain moves no parameter visibly).
/// Returns the final parameters; `final_rms` (optional) receives sqrt(mean r²).
template <class F>
Eigen::VectorXd levenbergMarquardt(F residuals, Eigen::VectorXd x, int m, int max_iterations = 30,
                                   double* final_rms = nullptr) {
  Eigen::VectorXd r_h(m);
  auto forward_difference = [&](const Eigen::VectorXd& at, const Eigen::VectorXd& r,
                                Eigen::MatrixXd& J) {
    for (int j = 0; j < static_cast<int>(at.size()); ++j) {
      const double h = 1e-6 * std::max(1.0, std::abs(at[j]));
      Eigen::VectorXd xh = at;
      xh[j] += h;
      if (!residuals(xh, r_h)) r_h = r;
      J.col(j) = (r_h - r) / h;
    }
  };
  return detail::levenbergMarquardtWith<false>(residuals, forward_difference, std::move(x), m,
                                               max_iterations, final_rms, 1e-6);
}

/// As levenbergMarquardt, with the Jacobian given: `jacobian(x, J)` fills J (m × n) at x
/// (a valid parameter vector). One evaluation per iteration instead of n + 1.
/// `min_relative_gain` replaces the stopping gain of one part in a million.
template <class F, class G>
Eigen::VectorXd levenbergMarquardtAnalytic(F residuals, G jacobian, Eigen::VectorXd x, int m,
                                           int max_iterations = 30, double* final_rms = nullptr,
                                           double min_relative_gain = 1e-6) {
  auto given = [&](const Eigen::VectorXd& at, const Eigen::VectorXd&, Eigen::MatrixXd& J) {
    jacobian(at, J);
  };
  return detail::levenbergMarquardtWith<false>(residuals, given, std::move(x), m, max_iterations,
                                               final_rms, min_relative_gain);
}

/// As levenbergMarquardtAnalytic, with the residuals and the Jacobian from one call:
/// `evaluate(x, r, J)` fills r (size m) and J (m × n) at x, or returns false for an
/// invalid x. Worth it when the Jacobian needs most of the residuals' work (the points'
/// offsets from a fitted axis or centre): one pass over the points per step instead of
/// two; only a rejected step's Jacobian is computed in vain.
template <class E>
Eigen::VectorXd levenbergMarquardtJoint(E evaluate, Eigen::VectorXd x, int m,
                                        int max_iterations = 30, double* final_rms = nullptr,
                                        double min_relative_gain = 1e-6) {
  auto unused = [](const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::MatrixXd&) {};
  return detail::levenbergMarquardtWith<true>(evaluate, unused, std::move(x), m, max_iterations,
                                              final_rms, min_relative_gain);
}

}  // namespace fclass
