#include "engine/relations/clear_above.h"

#include <algorithm>

#include "engine/relations/free_space.h"
#include "engine/relations/part_geometry.h"

namespace fclass {

ComponentSpec clearAboveSpec() {
  ComponentSpec s;
  s.id = "clear_above";
  s.kind = ComponentKind::kWholeObjectTest;
  s.doc = "no scan points stand on the surface within the given height";
  s.params = {
      ParamSpec::quantity("height", Dimension::kLength, 0.2, "height above the surface tested"),
      ParamSpec::number("max_occupied_fraction", 0.02, 0.0, 1.0,
                        "largest fraction of the surface over which scan points stand within "
                        "the height"),
  };
  s.roles = {{"surface", "the placeable surface", false}};
  s.implemented = true;
  return s;
}

namespace {
/// The box over the surface's rectangle (shrunk to 80%), from 1 cm above it to `height`,
/// sampled every height/10 (≥ 5 mm). Fails when scan points block more than
/// max_occupied_fraction of its columns; grade clearanceGrade (unseen space halves it at
/// most); value: the blocked fraction.
RelationResult evaluateClearAbove(const RelationCall& c) {
  const PartSetShape s = describeParts(c.scan, c.roles.at(0));
  const double h = c.params.number("height");
  const Box box = boxAboveSurface(s, h, std::min(0.01, h / 4), 0.8);
  const VolumeCensus census = censusBox(c.scan, c.space, box, std::max(0.005, h / 10));
  const double g = clearanceGrade(census, c.params.number("max_occupied_fraction"));
  if (g <= 0) return fails(census.blockedFraction(), "blocked above: " + describeCensus(census));
  return holds(g, census.blockedFraction(), describeCensus(census));
}
}  // namespace

RelationImpl clearAboveImpl() { return {"clear_above", evaluateClearAbove}; }

}  // namespace fclass
