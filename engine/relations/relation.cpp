#include "engine/relations/relation.h"

#include <cmath>

namespace fclass {

RelationResult holds(double grade, double value, std::string how) {
  RelationResult r;
  r.holds = true;
  r.grade = grade;
  r.value = value;
  r.reason = std::move(how);
  return r;
}

RelationResult fails(double value, std::string reason) {
  RelationResult r;
  r.value = value;
  r.reason = std::move(reason);
  return r;
}

double toleranceGrade(double dev, double tol) {
  if (!(tol > 0)) return dev <= 0 ? 1.0 : 0.0;
  const double z = dev / tol;
  return std::exp(-2.0 * z * z);
}

}  // namespace fclass
