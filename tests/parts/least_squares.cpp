#include "engine/parts/least_squares.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

using fclass::levenbergMarquardt;
using fclass::levenbergMarquardtAnalytic;
using fclass::levenbergMarquardtJoint;

namespace {

/// Points on the circle of centre (0.3, -0.2) and radius 0.5, at 40 angles over 300°,
/// pushed in and out by ±1 mm alternately.
std::vector<Eigen::Vector2d> circlePoints() {
  std::vector<Eigen::Vector2d> q;
  for (int k = 0; k < 40; ++k) {
    const double t = k * (300.0 / 40) * M_PI / 180;
    const double r = 0.5 + (k % 2 ? 0.001 : -0.001);
    q.emplace_back(0.3 + r * std::cos(t), -0.2 + r * std::sin(t));
  }
  return q;
}

/// Geometric circle residuals r_i = |q_i − c| − R for x = (cx, cy, R); invalid for R ≤ 0.
struct CircleProblem {
  std::vector<Eigen::Vector2d> q = circlePoints();
  int m() const { return static_cast<int>(q.size()); }
  bool residuals(const Eigen::VectorXd& x, Eigen::VectorXd& r) const {
    if (!(x[2] > 0)) return false;
    for (int i = 0; i < m(); ++i) r[i] = (q[i] - x.head<2>()).norm() - x[2];
    return true;
  }
  void jacobian(const Eigen::VectorXd& x, Eigen::MatrixXd& J) const {
    for (int i = 0; i < m(); ++i) {
      const Eigen::Vector2d d = q[i] - x.head<2>();
      const double len = d.norm();
      J(i, 0) = -d.x() / len;
      J(i, 1) = -d.y() / len;
      J(i, 2) = -1;
    }
  }
};

Eigen::VectorXd start() {
  Eigen::VectorXd x(3);
  x << 0.1, 0.1, 0.2;  // 0.36 m from the centre, radius 60% off
  return x;
}

}  // namespace

TEST_CASE("Levenberg-Marquardt fits a circle from a poor start, with each Jacobian form") {
  const CircleProblem p;
  auto res = [&](const Eigen::VectorXd& x, Eigen::VectorXd& r) { return p.residuals(x, r); };
  auto jac = [&](const Eigen::VectorXd& x, Eigen::MatrixXd& J) { p.jacobian(x, J); };
  auto joint = [&](const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd& J) {
    if (!p.residuals(x, r)) return false;
    p.jacobian(x, J);
    return true;
  };
  double rms_fd = 0, rms_analytic = 0, rms_joint = 0;
  const Eigen::VectorXd fd = levenbergMarquardt(res, start(), p.m(), 40, &rms_fd);
  const Eigen::VectorXd analytic =
      levenbergMarquardtAnalytic(res, jac, start(), p.m(), 40, &rms_analytic, 1e-10);
  const Eigen::VectorXd together =
      levenbergMarquardtJoint(joint, start(), p.m(), 40, &rms_joint, 1e-10);
  for (const Eigen::VectorXd* x : {&fd, &analytic, &together}) {
    CHECK((*x)[0] == Approx(0.3).margin(2e-4));
    CHECK((*x)[1] == Approx(-0.2).margin(2e-4));
    CHECK((*x)[2] == Approx(0.5).margin(2e-4));
  }
  // The ±1 mm pushes are the residuals left.
  CHECK(rms_analytic == Approx(0.001).epsilon(0.02));
  CHECK(rms_fd == Approx(rms_analytic).epsilon(1e-6));
  // The joint form takes the same steps: the Jacobian is the same function of x, only
  // computed at the trial instead of after its acceptance.
  CHECK(together == analytic);
  CHECK(rms_joint == rms_analytic);
}

TEST_CASE(
    "Levenberg-Marquardt rejects steps into invalid parameters and reports an invalid start") {
  const CircleProblem p;
  int invalid_trials = 0;
  // A radius limit just above the solution: steps that overshoot it are refused.
  auto joint = [&](const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd& J) {
    if (x[2] > 0.501) {
      ++invalid_trials;
      return false;
    }
    if (!p.residuals(x, r)) return false;
    p.jacobian(x, J);
    return true;
  };
  double rms = 0;
  const Eigen::VectorXd x = levenbergMarquardtJoint(joint, start(), p.m(), 40, &rms, 1e-10);
  CHECK(x[2] <= 0.501);
  CHECK(x[2] == Approx(0.5).margin(1e-3));
  CHECK(rms < 0.0015);

  Eigen::VectorXd bad = start();
  bad[2] = -1;  // a negative radius: no residuals at the start
  const Eigen::VectorXd unchanged = levenbergMarquardtJoint(joint, bad, p.m(), 40, &rms);
  CHECK(unchanged == bad);
  CHECK(std::isinf(rms));
}
