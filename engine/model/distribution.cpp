#include "engine/model/distribution.h"

#include <cmath>
#include <stdexcept>

namespace fclass {

namespace {

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// gaussian {mean, sigma}: grade = exp(-(x-mean)^2 / (2 sigma^2)).
std::string checkGaussian(const std::vector<double>& p) {
  if (!(p[1] > 0)) return "sigma must be > 0, got " + fmt(p[1]);
  return "";
}
double gradeGaussian(const std::vector<double>& p, double x) {
  const double z = (x - p[0]) / p[1];
  return std::exp(-0.5 * z * z);
}
double centreGaussian(const std::vector<double>& p) { return p[0]; }
double lowerGaussian(const std::vector<double>& p) { return p[0] - 3 * p[1]; }
double upperGaussian(const std::vector<double>& p) { return p[0] + 3 * p[1]; }

// uniform [min, max]: grade 1 inside, 0 outside.
std::string checkUniform(const std::vector<double>& p) {
  if (!(p[0] < p[1]))
    return "range [" + fmt(p[0]) + ", " + fmt(p[1]) + "] is empty or inverted (min must be < max)";
  return "";
}
double gradeUniform(const std::vector<double>& p, double x) {
  return (x >= p[0] && x <= p[1]) ? 1.0 : 0.0;
}
double centreUniform(const std::vector<double>& p) { return 0.5 * (p[0] + p[1]); }
double first(const std::vector<double>& p) { return p.front(); }
double last(const std::vector<double>& p) { return p.back(); }

// trapezoid [z1, n1, n2, z2]: 0 below z1, rising to 1 at n1, 1 up to n2, 0 at z2.
std::string checkTrapezoid(const std::vector<double>& p) {
  if (!(p[0] <= p[1] && p[1] <= p[2] && p[2] <= p[3]) || !(p[0] < p[3]))
    return "trapezoid [" + fmt(p[0]) + ", " + fmt(p[1]) + ", " + fmt(p[2]) + ", " + fmt(p[3]) +
           "] must satisfy z1 <= n1 <= n2 <= z2 with z1 < z2";
  return "";
}
double gradeTrapezoid(const std::vector<double>& p, double x) {
  if (x < p[0] || x > p[3]) return 0.0;
  if (x < p[1]) return (x - p[0]) / (p[1] - p[0]);
  if (x <= p[2]) return 1.0;
  return (p[3] - x) / (p[3] - p[2]);
}
double centreTrapezoid(const std::vector<double>& p) { return 0.5 * (p[1] + p[2]); }

// value v: a fixed quantity (a threshold); grade 1 at v (relative tolerance 1e-9).
std::string checkValue(const std::vector<double>&) { return ""; }
double gradeValue(const std::vector<double>& p, double x) {
  return std::abs(x - p[0]) <= 1e-9 * std::max(1.0, std::abs(p[0])) ? 1.0 : 0.0;
}

Registry<DistributionKind> makeKinds() {
  Registry<DistributionKind> r;
  r.add("gaussian", {"gaussian",
                     "normal distribution; grade exp(-(x-mean)^2/(2 sigma^2))",
                     DistributionForm::kMap,
                     {"mean", "sigma"},
                     checkGaussian,
                     gradeGaussian,
                     centreGaussian,
                     lowerGaussian,
                     upperGaussian});
  r.add("uniform", {"uniform",
                    "range [min, max]; grade 1 inside, 0 outside",
                    DistributionForm::kList,
                    {"min", "max"},
                    checkUniform,
                    gradeUniform,
                    centreUniform,
                    first,
                    last});
  r.add("trapezoid", {"trapezoid",
                      "[z1, n1, n2, z2]; grade 0 outside [z1, z2], 1 on [n1, n2], linear between",
                      DistributionForm::kList,
                      {"z1", "n1", "n2", "z2"},
                      checkTrapezoid,
                      gradeTrapezoid,
                      centreTrapezoid,
                      first,
                      last});
  r.add("value", {"value",
                  "a fixed quantity such as a threshold",
                  DistributionForm::kScalar,
                  {"value"},
                  checkValue,
                  gradeValue,
                  first,
                  first,
                  first});
  return r;
}

const DistributionKind& kindOf(const std::string& id) {
  const DistributionKind* k = distributionKinds().find(id);
  if (!k) throw std::logic_error("unknown distribution kind '" + id + "'");
  return *k;
}

}  // namespace

const Registry<DistributionKind>& distributionKinds() {
  static const Registry<DistributionKind> kinds = makeKinds();
  return kinds;
}

double Distribution::grade(double x_si) const {
  if (std::isnan(x_si)) return 0.0;
  return kindOf(kind).grade(params, x_si);
}
double Distribution::centre() const { return kindOf(kind).centre(params); }
double Distribution::lower() const { return kindOf(kind).lower(params); }
double Distribution::upper() const { return kindOf(kind).upper(params); }

Distribution Distribution::gaussian(double mean, double sigma, Dimension d) {
  return {"gaussian", {mean, sigma}, d, canonicalUnit(d)};
}
Distribution Distribution::uniform(double lo, double hi, Dimension d) {
  return {"uniform", {lo, hi}, d, canonicalUnit(d)};
}
Distribution Distribution::trapezoid(double z1, double n1, double n2, double z2, Dimension d) {
  return {"trapezoid", {z1, n1, n2, z2}, d, canonicalUnit(d)};
}
Distribution Distribution::value(double v, Dimension d) {
  return {"value", {v}, d, canonicalUnit(d)};
}

}  // namespace fclass
