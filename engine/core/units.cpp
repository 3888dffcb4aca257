#include "engine/core/units.h"

#include <array>

namespace fclass {

namespace {
constexpr double kPi = 3.14159265358979323846;

const std::vector<Unit>& unitTable() {
  static const std::vector<Unit> units = {
      {"m", Dimension::kLength, 1.0},   {"cm", Dimension::kLength, 1e-2},
      {"mm", Dimension::kLength, 1e-3}, {"m2", Dimension::kArea, 1.0},
      {"cm2", Dimension::kArea, 1e-4},  {"mm2", Dimension::kArea, 1e-6},
      {"m3", Dimension::kVolume, 1.0},  {"cm3", Dimension::kVolume, 1e-6},
      {"l", Dimension::kVolume, 1e-3},  {"ml", Dimension::kVolume, 1e-6},
      {"rad", Dimension::kAngle, 1.0},  {"deg", Dimension::kAngle, kPi / 180.0},
      {"1", Dimension::kNone, 1.0},
  };
  return units;
}
}  // namespace

const char* dimensionName(Dimension d) {
  switch (d) {
    case Dimension::kNone:
      return "none";
    case Dimension::kLength:
      return "length";
    case Dimension::kArea:
      return "area";
    case Dimension::kVolume:
      return "volume";
    case Dimension::kAngle:
      return "angle";
  }
  return "none";
}

const char* canonicalUnit(Dimension d) {
  switch (d) {
    case Dimension::kNone:
      return "1";
    case Dimension::kLength:
      return "m";
    case Dimension::kArea:
      return "m2";
    case Dimension::kVolume:
      return "m3";
    case Dimension::kAngle:
      return "rad";
  }
  return "1";
}

std::optional<Unit> findUnit(const std::string& symbol) {
  for (const Unit& u : unitTable())
    if (u.symbol == symbol) return u;
  return std::nullopt;
}

std::vector<std::string> unitSymbols(Dimension d) {
  std::vector<std::string> out;
  for (const Unit& u : unitTable())
    if (u.dimension == d) out.push_back(u.symbol);
  return out;
}

std::vector<std::string> allUnitSymbols() {
  std::vector<std::string> out;
  for (const Unit& u : unitTable()) out.push_back(u.symbol);
  return out;
}

std::optional<double> lengthUnitScale(const std::string& symbol) {
  std::optional<Unit> u = findUnit(symbol);
  if (!u || u->dimension != Dimension::kLength) return std::nullopt;
  return u->to_canonical;
}

}  // namespace fclass
