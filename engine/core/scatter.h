// The scatter matrix Σ d·dᵀ of 3-vectors, for principal axes and plane fits.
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

}  // namespace fclass
