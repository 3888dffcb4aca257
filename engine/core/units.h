// Physical units of parameters and measurements.
//
// Internally every quantity is SI: lengths in metres, areas in m², volumes in m³,
// angles in radians. YAML values carry a unit; `toCanonical` converts them.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace fclass {

/// What a quantity measures. Each dimension has one canonical (SI) unit.
enum class Dimension { kNone, kLength, kArea, kVolume, kAngle };

/// "length", "area", "volume", "angle" or "none".
const char* dimensionName(Dimension d);

/// The canonical unit of a dimension: "m", "m2", "m3", "rad" or "1".
const char* canonicalUnit(Dimension d);

struct Unit {
  std::string symbol;   ///< as written in YAML, e.g. "cm2"
  Dimension dimension;  ///< what it measures
  double to_canonical;  ///< multiply a value in this unit by this to get SI
};

/// The unit written as `symbol` ("m", "cm", "mm", "m2", "cm2", "mm2", "m3", "cm3",
/// "l", "ml", "deg", "rad", "1"), or nullopt when unknown.
std::optional<Unit> findUnit(const std::string& symbol);

/// All unit symbols of one dimension, in declaration order (for messages and schemas).
std::vector<std::string> unitSymbols(Dimension d);

/// All known unit symbols.
std::vector<std::string> allUnitSymbols();

/// Length units accepted for scan files: "m", "cm", "mm". Returns metres per unit.
std::optional<double> lengthUnitScale(const std::string& symbol);

}  // namespace fclass
