// Sums of 3-vectors and of their outer products (means, scatter matrices), for
// principal axes, plane fits and normals, kept as plain numbers so that hot loops do not
// stall on Eigen temporaries.
#pragma once

#include <Eigen/Core>

namespace fclass {

/// Σ d·dᵀ over the added vectors (units: those of d, squared), kept as its six distinct
/// entries. The sums are the same, bit for bit, as adding `d * d.transpose()` to a
/// Matrix3d vector by vector (x·y and y·x are the same product), but without the 3×3
/// temporary, whose partial stores stall the next addition's loads in a tight loop.
class Scatter3 {
 public:
  void add(const Eigen::Vector3d& d) {
    xx_ += d.x() * d.x(), xy_ += d.x() * d.y(), xz_ += d.x() * d.z();
    yy_ += d.y() * d.y(), yz_ += d.y() * d.z(), zz_ += d.z() * d.z();
  }
  /// Adds another scatter's sums (as adding the two matrices).
  Scatter3& operator+=(const Scatter3& o) {
    xx_ += o.xx_, xy_ += o.xy_, xz_ += o.xz_, yy_ += o.yy_, yz_ += o.yz_, zz_ += o.zz_;
    return *this;
  }
  /// The symmetric matrix.
  Eigen::Matrix3d matrix() const {
    Eigen::Matrix3d m;
    m << xx_, xy_, xz_, xy_, yy_, yz_, xz_, yz_, zz_;
    return m;
  }

 private:
  double xx_ = 0, xy_ = 0, xz_ = 0, yy_ = 0, yz_ = 0, zz_ = 0;
};

/// Σ p of 3-vectors as three plain sums: `sum += p` on an Eigen vector built from
/// scalars (a cast from floats) in a loop is stored in halves and reloaded whole, a
/// failed store forward per addition. Same sums, bit for bit.
class Sum3 {
 public:
  void add(const Eigen::Vector3d& p) { x_ += p.x(), y_ += p.y(), z_ += p.z(); }
  Sum3& operator+=(const Sum3& o) {
    x_ += o.x_, y_ += o.y_, z_ += o.z_;
    return *this;
  }
  Eigen::Vector3d value() const { return {x_, y_, z_}; }

 private:
  double x_ = 0, y_ = 0, z_ = 0;
};

/// Σ p and Σ p·pᵀ of 3-vectors: a point set's raw first and second moments.
class Moments3 {
 public:
  void add(const Eigen::Vector3d& p) {
    sum_.add(p);
    scatter_.add(p);
  }
  Moments3& operator+=(const Moments3& o) {
    sum_ += o.sum_;
    scatter_ += o.scatter_;
    return *this;
  }
  Eigen::Vector3d sum() const { return sum_.value(); }
  const Scatter3& scatter() const { return scatter_; }

 private:
  Sum3 sum_;
  Scatter3 scatter_;
};

}  // namespace fclass
