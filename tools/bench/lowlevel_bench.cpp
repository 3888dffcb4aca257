// Times every low-level stage on 640×480 frames and, in the same run and on the same
// input, PCL's IntegralImageNormalEstimation + OrganizedMultiPlaneSegmentation and
// pcl::RegionGrowing; prints a table with ratios. Our whole segmentation is also timed at
// --stride 2 (every second row and column) against PCL on the full frame. Single-threaded; each
// figure is the median over --runs runs of the thread's CPU time (robust on a shared machine; wall
// time is printed too). The heap is set up as fclass sets it (setUpHeapForFrames: freed
// memory kept for reuse, huge pages where offered), so that every run after
// the first computes in memory it already touched: on this kind of virtual machine a fresh
// page costs microseconds and varies with the host, and large per-run allocations (PCL's
// integral images) otherwise make the baseline several times slower than its arithmetic.
// --cold keeps the allocator's defaults (first-frame latency, page faults included).
//
// Usage: fclass-lowlevel-bench [SCAN.pcd ...] [--runs N] [--cold]
//   default: ../shared/data/real/mosd/learn33_o5.pcd (cropped to one object),
//   ../shared/data/real/pcl/tsm_mug.pcd and rg_chair.pcd (whole real scenes), plus a
//   synthetic full frame.
#include <pcl/features/integral_image_normal.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/organized_multi_plane_segmentation.h>
#include <pcl/segmentation/region_growing.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/heap_setup.h"
#include "engine/io/scan_reader.h"
#include "engine/io/scan_stride.h"
#include "engine/lowlevel/low_level.h"
#include "engine/parts/segment_scan.h"
#include "tests/lowlevel/synthetic_scene.h"

namespace {

struct Timing {
  double cpu_ms = 0, wall_ms = 0;
};

double threadCpuMs() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

Timing timeOnce(const std::function<void()>& f) {
  const auto w0 = std::chrono::steady_clock::now();
  const double c0 = threadCpuMs();
  f();
  Timing t;
  t.cpu_ms = threadCpuMs() - c0;
  t.wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count();
  return t;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

/// A cluttered synthetic 640×480 frame: floor, three boxes, two cylinders; every pixel
/// valid except Kinect-like dropouts.
fclass::Scan syntheticFrame() {
  fclass::test::SyntheticScene s;
  s.boxes.push_back({{-0.35, -0.1, 0}, {-0.1, 0.1, 0.3}});
  s.boxes.push_back({{0.05, 0.1, 0}, {0.35, 0.3, 0.2}});
  s.boxes.push_back({{-0.05, -0.35, 0}, {0.05, -0.25, 0.45}});
  s.cylinders.push_back({{0.25, -0.2}, 0.05, 0, 0.15});
  s.cylinders.push_back({{-0.3, 0.35}, 0.08, 0, 0.35});
  s.eye = {0.0, -1.2, 0.9};
  s.target = {0.0, 0.0, 0.1};
  s.noise_k = 1.5e-3;
  s.dropout = 0.005;
  fclass::Scan scan = s.render();
  scan.source = "synthetic 640x480 (floor, 3 boxes, 2 cylinders)";
  return scan;
}

void bench(const fclass::Scan& scan, int runs) {
  std::printf("\n== %s: %dx%d, %zu valid points, %d runs\n", scan.source.c_str(), scan.width,
              scan.height, scan.validCount(), runs);
  // Ours.
  std::vector<double> n_ms, p_ms, i_ms, e_ms, r_ms, g_ms, total_cpu, total_wall;
  fclass::LowLevelResult res;
  for (int k = 0; k < runs; ++k) {
    const Timing t = timeOnce([&] { res = fclass::runLowLevel(scan, fclass::LowLevelOptions{}); });
    n_ms.push_back(res.timing.normals_ms);
    p_ms.push_back(res.timing.support_plane_ms);
    i_ms.push_back(res.timing.isolation_ms);
    e_ms.push_back(res.timing.edges_ms);
    r_ms.push_back(res.timing.regions_ms);
    g_ms.push_back(res.timing.graph_ms);
    total_cpu.push_back(t.cpu_ms);
    total_wall.push_back(t.wall_ms);
  }
  // Ours, the whole segmentation: the low level, then merging into parts, their fits and
  // relations, containers and blobs (what `fclass segment` does after reading).
  std::vector<double> seg_cpu, seg_wall, parts_ms, mid_ms;
  std::size_t seg_parts = 0;
  for (int k = 0; k < runs; ++k) {
    fclass::SegmentedScan seg;
    const Timing t = timeOnce([&] { seg = fclass::segmentScan(scan); });
    seg_cpu.push_back(t.cpu_ms);
    seg_wall.push_back(t.wall_ms);
    parts_ms.push_back(seg.timing.parts);
    mid_ms.push_back(seg.timing.midlevel);
    seg_parts = seg.parts.size();
  }
  // Ours at stride 2, as `fclass segment --stride 2` reads the frame: every second row and
  // column (the time includes taking them), then the whole segmentation.
  constexpr int kStride = 2;
  std::vector<double> strided_cpu;
  std::size_t strided_parts = 0;
  for (int k = 0; k < runs; ++k) {
    fclass::SegmentedScan seg;
    const Timing t =
        timeOnce([&] { seg = fclass::segmentScan(fclass::strideScan(scan, kStride)); });
    strided_cpu.push_back(t.cpu_ms);
    strided_parts = seg.parts.size();
  }
  // PCL on the same points.
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(scan.width, scan.height);
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    const auto& p = scan.points[i];
    (*cloud)[i] = pcl::PointXYZ(p.x(), p.y(), p.z());
  }
  cloud->is_dense = false;
  std::vector<double> pn_cpu, pn_wall, po_cpu, po_wall, prg_cpu, prg_wall;
  std::size_t pcl_planes = 0, pcl_regions = 0;
  for (int k = 0; k < runs; ++k) {
    auto normals = std::make_shared<pcl::PointCloud<pcl::Normal>>();
    Timing tn = timeOnce([&] {
      pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
      ne.setNormalEstimationMethod(ne.COVARIANCE_MATRIX);
      ne.setMaxDepthChangeFactor(0.02f);
      ne.setNormalSmoothingSize(10.0f);
      ne.setInputCloud(cloud);
      ne.compute(*normals);
    });
    pn_cpu.push_back(tn.cpu_ms);
    pn_wall.push_back(tn.wall_ms);
    // Fresh outputs on every call: OMPS crashes when they are reused.
    std::vector<pcl::PlanarRegion<pcl::PointXYZ>,
                Eigen::aligned_allocator<pcl::PlanarRegion<pcl::PointXYZ>>>
        regions;
    std::vector<pcl::ModelCoefficients> coefficients;
    std::vector<pcl::PointIndices> inliers, label_indices, boundary_indices;
    auto labels = std::make_shared<pcl::PointCloud<pcl::Label>>();
    Timing to = timeOnce([&] {
      pcl::OrganizedMultiPlaneSegmentation<pcl::PointXYZ, pcl::Normal, pcl::Label> mps;
      mps.setMinInliers(1000);
      mps.setAngularThreshold(2.0 * M_PI / 180);
      mps.setDistanceThreshold(0.02);
      mps.setInputNormals(normals);
      mps.setInputCloud(cloud);
      mps.segmentAndRefine(regions, coefficients, inliers, labels, label_indices, boundary_indices);
    });
    po_cpu.push_back(to.cpu_ms);
    po_wall.push_back(to.wall_ms);
    pcl_planes = regions.size();
    // RegionGrowing on the valid points with finite normals (it needs a search tree).
    auto indices = std::make_shared<pcl::Indices>();
    for (std::size_t i = 0; i < cloud->size(); ++i)
      if (std::isfinite((*cloud)[i].z) && std::isfinite((*normals)[i].normal_x))
        indices->push_back(static_cast<int>(i));
    std::vector<pcl::PointIndices> clusters;
    Timing tr = timeOnce([&] {
      auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
      pcl::RegionGrowing<pcl::PointXYZ, pcl::Normal> rg;
      rg.setMinClusterSize(30);
      rg.setSearchMethod(tree);
      rg.setNumberOfNeighbours(8);
      rg.setInputCloud(cloud);
      rg.setIndices(indices);
      rg.setInputNormals(normals);
      rg.setSmoothnessThreshold(10.0f / 180.0f * static_cast<float>(M_PI));
      rg.setCurvatureThreshold(0.035f);
      rg.extract(clusters);
    });
    prg_cpu.push_back(tr.cpu_ms);
    prg_wall.push_back(tr.wall_ms);
    pcl_regions = clusters.size();
  }
  const double ours = median(total_cpu), pn = median(pn_cpu), po = median(po_cpu),
               prg = median(prg_cpu);
  std::printf("%-46s %9s\n", "stage (median thread CPU ms)", "ms");
  std::printf("%-46s %9.2f\n", "ours: normals (plane subsample + clusters)", median(n_ms));
  std::printf("%-46s %9.2f\n", "ours: support plane", median(p_ms));
  std::printf("%-46s %9.2f\n", "ours: object isolation", median(i_ms));
  std::printf("%-46s %9.2f\n", "ours: jump + crease edges", median(e_ms));
  std::printf("%-46s %9.2f\n", "ours: region growing", median(r_ms));
  std::printf("%-46s %9.2f\n", "ours: region graph", median(g_ms));
  std::printf("%-46s %9.2f   (wall %.2f)\n", "ours: whole low level", ours, median(total_wall));
  std::printf("%-46s %9.2f   (wall)\n", "ours: parts (merging, fits, relations)", median(parts_ms));
  std::printf("%-46s %9.2f   (wall)\n", "ours: mid level (blobs, containers)", median(mid_ms));
  std::printf("%-46s %9.2f   (wall %.2f)\n", "ours: whole segmentation (+ parts, mid level)",
              median(seg_cpu), median(seg_wall));
  std::printf("%-46s %9.2f   (%zu parts)\n", "ours: whole segmentation at --stride 2",
              median(strided_cpu), strided_parts);
  std::printf("%-46s %9.2f   (wall %.2f)\n", "PCL IntegralImageNormalEstimation", pn,
              median(pn_wall));
  std::printf("%-46s %9.2f   (wall %.2f)\n", "PCL OrganizedMultiPlaneSegmentation", po,
              median(po_wall));
  std::printf("%-46s %9.2f\n", "PCL normals + OMPS", pn + po);
  std::printf("%-46s %9.2f   (wall %.2f)\n", "PCL RegionGrowing (k-d tree + extract)", prg,
              median(prg_wall));
  std::printf(
      "result: ours %zu clusters, %zu regions, %zu graph edges, %zu parts; PCL %zu planes, %zu "
      "regions\n",
      res.clusters.size(), res.regions.size(), res.graph.size(), seg_parts, pcl_planes,
      pcl_regions);
  std::printf("ratio ours whole low level / (PCL normals + OMPS) = %.3f  (target <= 0.5)\n",
              ours / (pn + po));
  std::printf("ratio ours whole segmentation / (PCL normals + OMPS) = %.3f  (target <= 0.5)\n",
              median(seg_cpu) / (pn + po));
  std::printf(
      "ratio ours whole segmentation at --stride 2 / (PCL normals + OMPS, full frame) = %.3f  "
      "(target <= 0.5)\n",
      median(strided_cpu) / (pn + po));
  std::printf("ratio ours whole low level / (PCL normals + OMPS + RegionGrowing) = %.3f\n",
              ours / (pn + po + prg));
  std::printf("ratio ours normals / PCL normals = %.3f\n", median(n_ms) / pn);
}

}  // namespace

int main(int argc, char** argv) {
  setenv("OMP_NUM_THREADS", "1", 1);
  int runs = 7;
  bool cold = false;
  std::vector<std::string> files;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--runs" && k + 1 < argc)
      runs = std::max(1, std::atoi(argv[++k]));
    else if (a == "--cold")
      cold = true;
    else
      files.push_back(a);
  }
  if (!cold) fclass::setUpHeapForFrames();
  std::printf("memory: %s\n", cold ? "cold (allocator defaults, page faults counted)"
                                   : "warm (freed memory reused across runs)");
  const bool defaults = files.empty();
  // A cropped tabletop frame (the object alone), two whole real scenes, then synthetic.
  if (defaults)
    files = {"../shared/data/real/mosd/learn33_o5.pcd", "../shared/data/real/pcl/tsm_mug.pcd",
             "../shared/data/real/pcl/rg_chair.pcd"};
  try {
    for (const auto& f : files) bench(fclass::readScan(f), runs);
    if (defaults) bench(syntheticFrame(), runs);
  } catch (const fclass::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
