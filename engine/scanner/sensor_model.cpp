#include "engine/scanner/sensor_model.h"

#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

#include "engine/core/error.h"

namespace fclass {

namespace {

constexpr double kDegToRad = M_PI / 180.0;

bool check(bool ok, const std::string& field, double value, const std::string& bound,
           std::string* why) {
  if (ok) return true;
  if (why != nullptr) {
    std::ostringstream os;
    os << field << " = " << value << " " << bound;
    *why = os.str();
  }
  return false;
}

}  // namespace

bool SensorOptions::IsValid(std::string* why) const {
  auto finite = [](double v) { return std::isfinite(v); };
  return check(width >= 1 && width <= 16384, "width", width, "must be in [1, 16384]", why) &&
         check(height >= 1 && height <= 16384, "height", height, "must be in [1, 16384]", why) &&
         check(finite(fx) && fx > 0, "fx", fx, "must be > 0 pixels", why) &&
         check(finite(fy) && fy > 0, "fy", fy, "must be > 0 pixels", why) &&
         check(finite(cx), "cx", cx, "must be finite", why) &&
         check(finite(cy), "cy", cy, "must be finite", why) &&
         check(fov_x_deg > 0 && fov_x_deg < 180, "fov_x_deg", fov_x_deg,
               "must be in (0, 180) degrees", why) &&
         check(fov_y_deg > 0 && fov_y_deg < 180, "fov_y_deg", fov_y_deg,
               "must be in (0, 180) degrees", why) &&
         check(noise_sigma_m >= 0 && finite(noise_sigma_m), "noise_sigma_m", noise_sigma_m,
               "must be >= 0 m", why) &&
         check(noise_sigma_per_m2 >= 0 && finite(noise_sigma_per_m2), "noise_sigma_per_m2",
               noise_sigma_per_m2, "must be >= 0 1/m", why) &&
         check(quantization_m >= 0 && quantization_m <= 0.1, "quantization_m", quantization_m,
               "must be in [0, 0.1] m", why) &&
         check(max_incidence_deg > 0 && max_incidence_deg <= 90, "max_incidence_deg",
               max_incidence_deg, "must be in (0, 90] degrees", why) &&
         check(dropout_rate >= 0 && dropout_rate < 1, "dropout_rate", dropout_rate,
               "must be in [0, 1)", why) &&
         check(min_range_m >= 0 && finite(min_range_m), "min_range_m", min_range_m,
               "must be >= 0 m", why) &&
         check(max_range_m > min_range_m && max_range_m <= 1e4, "max_range_m", max_range_m,
               "must be in (min_range_m, 10000] m", why);
}

Eigen::Vector3d SensorOptions::rayDirection(int u, int v) const {
  if (projection == Projection::kPinhole) {
    return Eigen::Vector3d((u - cx) / fx, (v - cy) / fy, 1.0).normalized();
  }
  const double theta = (u - 0.5 * (width - 1)) * (fov_x_deg / width) * kDegToRad;
  const double phi = (v - 0.5 * (height - 1)) * (fov_y_deg / height) * kDegToRad;
  return Eigen::Vector3d(std::sin(theta) * std::cos(phi), std::sin(phi),
                         std::cos(theta) * std::cos(phi));
}

std::optional<Eigen::Vector2d> SensorOptions::project(const Eigen::Vector3d& p) const {
  if (p.z() <= 0.0) return std::nullopt;
  if (projection == Projection::kPinhole) {
    return Eigen::Vector2d(fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy);
  }
  const double r = p.norm();
  const double phi = std::asin(p.y() / r);
  const double theta = std::atan2(p.x(), p.z());
  return Eigen::Vector2d(theta / (fov_x_deg / width * kDegToRad) + 0.5 * (width - 1),
                         phi / (fov_y_deg / height * kDegToRad) + 0.5 * (height - 1));
}

double SensorOptions::depthOf(const Eigen::Vector3d& dir, double range) const {
  return projection == Projection::kPinhole ? range * dir.z() : range;
}

SensorOptions SensorOptions::noiseless() const {
  SensorOptions o = *this;
  o.noise_sigma_m = 0.0;
  o.noise_sigma_per_m2 = 0.0;
  o.quantization_m = 0.0;
  o.dropout_rate = 0.0;
  return o;
}

namespace {

// The numeric fields, by name (one list instead of a chain of comparisons).
const std::vector<std::pair<std::string, double SensorOptions::*>>& numericFields() {
  static const std::vector<std::pair<std::string, double SensorOptions::*>> fields = {
      {"fx", &SensorOptions::fx},
      {"fy", &SensorOptions::fy},
      {"cx", &SensorOptions::cx},
      {"cy", &SensorOptions::cy},
      {"fov_x_deg", &SensorOptions::fov_x_deg},
      {"fov_y_deg", &SensorOptions::fov_y_deg},
      {"noise_sigma_m", &SensorOptions::noise_sigma_m},
      {"noise_sigma_per_m2", &SensorOptions::noise_sigma_per_m2},
      {"quantization_m", &SensorOptions::quantization_m},
      {"max_incidence_deg", &SensorOptions::max_incidence_deg},
      {"dropout_rate", &SensorOptions::dropout_rate},
      {"min_range_m", &SensorOptions::min_range_m},
      {"max_range_m", &SensorOptions::max_range_m},
  };
  return fields;
}

}  // namespace

std::vector<std::string> sensorFieldNames() {
  std::vector<std::string> names = {"projection", "width", "height"};
  for (const auto& [name, member] : numericFields()) names.push_back(name);
  return names;
}

void setSensorField(SensorOptions& options, const std::string& name, const std::string& value) {
  auto bad = [&](const std::string& what) {
    return InputError("sensor field " + name + ": '" + value + "' is not " + what);
  };
  if (name == "projection") {
    if (value == "pinhole") {
      options.projection = Projection::kPinhole;
    } else if (value == "angular_grid") {
      options.projection = Projection::kAngularGrid;
    } else {
      throw bad("pinhole or angular_grid");
    }
    return;
  }
  if (name == "width" || name == "height") {
    size_t used = 0;
    int v = 0;
    try {
      v = std::stoi(value, &used);
    } catch (const std::exception&) {
      throw bad("an integer");
    }
    if (used != value.size()) throw bad("an integer");
    (name == "width" ? options.width : options.height) = v;
    return;
  }
  for (const auto& [field, member] : numericFields()) {
    if (field != name) continue;
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(value, &used);
    } catch (const std::exception&) {
      throw bad("a number");
    }
    if (used != value.size()) throw bad("a number");
    options.*member = v;
    return;
  }
  throw InputError("unknown sensor field '" + name + "' (known: " + joinIds(sensorFieldNames()) +
                   ")");
}

const Registry<SensorModel>& sensorModels() {
  static const Registry<SensorModel> registry = [] {
    Registry<SensorModel> r;
    SensorOptions kinect;  // the defaults above are the Kinect's
    r.add("kinect", {"Kinect-like structured-light camera: 640x480 pinhole, fx = fy = 525 px, "
                     "sigma = 1.5e-3 z^2 m, 1 mm steps, no return past 78 deg incidence, "
                     "0.5 % dropouts, 0.1-10 m",
                     kinect});
    SensorOptions laser;
    laser.projection = Projection::kAngularGrid;
    laser.width = 480;
    laser.height = 480;
    laser.fov_x_deg = 30.0;
    laser.fov_y_deg = 30.0;
    laser.noise_sigma_m = 2e-4;
    laser.noise_sigma_per_m2 = 0.0;
    laser.quantization_m = 1e-4;
    laser.max_incidence_deg = 80.0;
    laser.dropout_rate = 0.001;
    laser.min_range_m = 0.05;
    laser.max_range_m = 5.0;
    r.add("laser", {"Cyberware-like laser range scanner: 480x480 grid of rays over 30x30 deg, "
                    "sigma = 0.2 mm, 0.1 mm steps, no return past 80 deg incidence, "
                    "0.1 % dropouts, 0.05-5 m",
                    laser});
    return r;
  }();
  return registry;
}

SensorOptions sensorOptions(const std::string& id) {
  const SensorModel* m = sensorModels().find(id);
  if (m == nullptr) {
    throw InputError("unknown sensor '" + id + "' (known: " + joinIds(sensorModels().ids()) + ")");
  }
  return m->options;
}

}  // namespace fclass
