#include "engine/lowlevel/neighbourhood.h"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <numeric>

namespace fclass {

std::vector<float> pointRanges(const Scan& scan) {
  std::vector<float> r(scan.points.size());
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = (scan.points[i] - scan.sensor_origin).norm();
  return r;
}

Neighbourhood Neighbourhood::grid(const Scan& scan) {
  Neighbourhood nb;
  nb.organized_ = true;
  nb.width_ = scan.width;
  nb.height_ = scan.height;
  nb.n_ = scan.points.size();
  nb.valid_.resize(nb.n_);
  for (std::size_t i = 0; i < nb.n_; ++i) nb.valid_[i] = !Scan::isHole(scan.points[i]);
  return nb;
}

Neighbourhood Neighbourhood::knn(const Scan& scan, int k_store, int k_graph) {
  const int k = k_store;
  Neighbourhood nb;
  nb.organized_ = false;
  nb.k_graph_ = k_graph;
  nb.width_ = static_cast<int>(scan.points.size());
  nb.height_ = 1;
  nb.n_ = scan.points.size();
  nb.valid_.resize(nb.n_);
  for (std::size_t i = 0; i < nb.n_; ++i) nb.valid_[i] = !Scan::isHole(scan.points[i]);
  nb.offsets_.assign(nb.n_ + 1, 0);

  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::vector<int> cloud_to_scan;
  for (std::size_t i = 0; i < nb.n_; ++i) {
    if (!nb.valid_[i]) continue;
    const auto& p = scan.points[i];
    cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    cloud_to_scan.push_back(static_cast<int>(i));
  }
  std::vector<float> nearest;
  if (cloud->size() > 1) {
    pcl::KdTreeFLANN<pcl::PointXYZ> tree(/*sorted=*/true);
    tree.setInputCloud(cloud);
    const int kk = std::min<int>(k + 1, static_cast<int>(cloud->size()));
    std::vector<int> idx(kk);
    std::vector<float> d2(kk);
    std::vector<std::pair<float, int>> found;
    std::size_t c = 0;
    for (std::size_t i = 0; i < nb.n_; ++i) {
      nb.offsets_[i] = static_cast<int>(nb.indices_.size());
      if (!nb.valid_[i]) continue;
      const int got = tree.nearestKSearch(static_cast<int>(c), kk, idx, d2);
      found.clear();
      for (int m = 0; m < got; ++m) {
        const int j = cloud_to_scan[idx[m]];
        if (j != static_cast<int>(i)) found.emplace_back(d2[m], j);
      }
      std::sort(found.begin(), found.end());
      if (static_cast<int>(found.size()) > k) found.resize(k);
      if (!found.empty()) nearest.push_back(std::sqrt(found.front().first));
      for (const auto& [d, j] : found) nb.indices_.push_back(j);
      ++c;
    }
  }
  nb.offsets_[nb.n_] = static_cast<int>(nb.indices_.size());
  if (!nearest.empty()) {
    std::nth_element(nearest.begin(), nearest.begin() + nearest.size() / 2, nearest.end());
    nb.median_spacing_ = nearest[nearest.size() / 2];
  }
  return nb;
}

}  // namespace fclass
