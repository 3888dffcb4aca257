#include "engine/core/scatter.h"

#include <catch2/catch.hpp>
#include <random>
#include <vector>

TEST_CASE("Scatter3 sums the same outer products as a Matrix3d, bit for bit", "[core]") {
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0, 1);
  std::vector<Eigen::Vector3d> v(1000);
  for (auto& d : v) d = Eigen::Vector3d(g(rng), 0.01 * g(rng), 1e3 + g(rng));
  Eigen::Matrix3d reference = Eigen::Matrix3d::Zero();
  fclass::Scatter3 first, second;
  for (size_t k = 0; k < v.size(); ++k) {
    reference += v[k] * v[k].transpose();
    (k < 400 ? first : second).add(v[k]);
  }
  fclass::Scatter3 all;
  for (const auto& d : v) all.add(d);
  CHECK(all.matrix() == reference);  // exact, not approximate
  // Two partial scatters added: the same as adding the two partial matrices.
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero(), b = Eigen::Matrix3d::Zero();
  for (size_t k = 0; k < v.size(); ++k) (k < 400 ? a : b) += v[k] * v[k].transpose();
  first += second;
  CHECK(first.matrix() == a + b);
  CHECK(fclass::Scatter3().matrix() == Eigen::Matrix3d::Zero());
}

TEST_CASE("Sum3 and Moments3 give the sums of Eigen accumulation, bit for bit", "[core]") {
  std::mt19937 rng(9);
  std::normal_distribution<double> g(0, 1);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  fclass::Sum3 s;
  fclass::Moments3 m, first, second;
  for (int k = 0; k < 500; ++k) {
    // Floats cast to double, as scan points are.
    const Eigen::Vector3d p =
        Eigen::Vector3f(static_cast<float>(g(rng)), static_cast<float>(2 + g(rng)),
                        static_cast<float>(1e2 * g(rng)))
            .cast<double>();
    sum += p;
    scatter += p * p.transpose();
    s.add(p);
    m.add(p);
    (k < 200 ? first : second).add(p);
  }
  CHECK(s.value() == sum);
  CHECK(m.sum() == sum);
  CHECK(m.scatter().matrix() == scatter);
  first += second;
  CHECK(first.sum().isApprox(sum, 1e-15));
  CHECK(fclass::Sum3().value() == Eigen::Vector3d::Zero());
}
