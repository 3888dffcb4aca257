#include "engine/io/scan_stride.h"

#include <cstddef>
#include <stdexcept>

namespace fclass {

Scan strideScan(const Scan& scan, int stride) {
  if (stride < 1) throw std::invalid_argument("strideScan: stride must be at least 1");
  if (stride == 1) return scan;
  Scan out;
  out.sensor_origin = scan.sensor_origin;
  out.source = scan.source;
  out.stride = scan.stride * stride;
  const bool labelled = !scan.labels.empty();
  auto keep = [&](std::size_t i) {
    out.points.push_back(scan.points[i]);
    if (labelled) out.labels.push_back(scan.labels[i]);
  };
  if (scan.organized()) {
    out.width = (scan.width + stride - 1) / stride;
    out.height = (scan.height + stride - 1) / stride;
    out.points.reserve(static_cast<std::size_t>(out.width) * out.height);
    for (int v = 0; v < scan.height; v += stride)
      for (int u = 0; u < scan.width; u += stride)
        keep(static_cast<std::size_t>(v) * scan.width + u);
  } else {
    const std::size_t step = static_cast<std::size_t>(stride) * stride;
    for (std::size_t i = 0; i < scan.points.size(); i += step) keep(i);
    out.width = static_cast<int>(out.points.size());
    out.height = 1;
  }
  return out;
}

}  // namespace fclass
