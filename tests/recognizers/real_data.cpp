// The mug recognizers on real and rendered scans (../shared/data/real, ../shared/data/cad):
// on mugs whose handle is visible, container and handle hypotheses above 0.5 on the true
// parts (the handle touches the container's parts and stands out of them); on bowls,
// cans and boxes, no handle hypothesis reaches 0.5. Scans are segmented by segmentScan
// with the space oracle, as `fclass hypotheses` does.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "engine/io/scan_reader.h"
#include "engine/model/bundled_paths.h"
#include "engine/model/model_library.h"
#include "engine/parts/segment_scan.h"
#include "engine/recognizers/builtin_catalog.h"
#include "engine/recognizers/recognizer.h"
#include "engine/relations/connected.h"

using namespace fclass;
namespace fs = std::filesystem;

namespace {

const std::string kData = std::string(FCLASS_SOURCE_DIR) + "/../shared/data";

/// Rows of manifest.csv as maps (quoted fields with commas handled).
std::vector<std::map<std::string, std::string>> manifest(const std::string& dir) {
  std::ifstream in(dir + "/manifest.csv");
  std::vector<std::map<std::string, std::string>> rows;
  std::string line;
  std::vector<std::string> header;
  auto split = [](const std::string& l) {
    std::vector<std::string> out;
    std::string cur;
    bool quoted = false;
    for (char c : l) {
      if (c == '"')
        quoted = !quoted;
      else if (c == ',' && !quoted)
        out.push_back(cur), cur.clear();
      else
        cur += c;
    }
    out.push_back(cur);
    return out;
  };
  while (std::getline(in, line)) {
    if (header.empty()) {
      header = split(line);
      continue;
    }
    const std::vector<std::string> f = split(line);
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < header.size() && i < f.size(); ++i) row[header[i]] = f[i];
    rows.push_back(row);
  }
  return rows;
}

struct MugResult {
  const Hypothesis* container = nullptr;
  const Hypothesis* handle = nullptr;
  std::vector<Hypothesis> containers, handles;
  SegmentedScan seg;
};

MugResult runMug(const std::string& file, const std::map<std::string, std::string>& row) {
  static const ModelLibrary lib =
      loadModelLibrary({bundledClassesDir(), bundledPatternsDir()}, builtinCatalog());
  const ClassModel* mug = lib.findClass("mug");
  REQUIRE(mug != nullptr);
  ReadOptions ro;
  ro.units = row.at("units").empty() ? "m" : row.at("units");
  const Scan scan = readScan(file, ro);
  SegmentOptions so;
  so.lowlevel.up = parseUpVector(row.at("up").empty() ? "ground" : row.at("up"));
  MugResult r;
  r.seg = segmentScan(scan, so);
  const SpaceOracle space(scan, r.seg.sensor_to_object, so.oracle);
  const CueSet none;
  for (const char* name : {"container", "handle"}) {
    const PartModel* part = mug->part(name);
    REQUIRE(part != nullptr);
    const RecognizerCall call{
        r.seg, part->params,
        selectPatterns(*lib.patternsFor(part->recognizer), part->design_patterns), none, &space};
    (std::string(name) == "container" ? r.containers : r.handles) =
        recognizerImpls().find(part->recognizer)->propose(call);
  }
  if (!r.containers.empty() && r.containers[0].accepted()) r.container = &r.containers[0];
  if (!r.handles.empty() && r.handles[0].accepted()) r.handle = &r.handles[0];
  return r;
}

/// Visible-handle rows that the mug class rejects by its dimensions, and why; they are
/// checked to still be rejected, so that a change in the recognizers shows up here.
/// cup_coffee_saucer is labelled `mug` but was rendered at 4.3 cm overall (cup and
/// saucer): smaller than any real espresso cup (about 6 cm tall), so no mug-sized drink
/// fits and no finger fits its handle. The mug class keeps its ranges rather than being
/// widened for one miniature.
const std::map<std::string, std::string> kOutsideMugDimensions = {
    {"cad/cup_coffee_saucer.pcd",
     "a miniature cup, filled: the coffee surface 7 mm below its rim is a closed top to the "
     "sensor, and the handle's grasp length is 1.6 cm, below [2.5, 4, 12, 15] cm "
     "(its loop leaves no room for a finger); the handle itself is one part"},
};

}  // namespace

TEST_CASE("real data: mugs with a visible handle have container and handle above 0.5") {
  int checked = 0;
  for (const std::string set : {"real", "cad"}) {
    for (const auto& row : manifest(kData + "/" + set)) {
      if (row.at("handle_visible") != "yes") continue;
      const std::string key = set + "/" + row.at("file");
      INFO(key);
      const MugResult r = runMug(kData + "/" + key, row);
      const bool ok = r.container && r.handle && r.container->grade > 0.5 && r.handle->grade > 0.5;
      if (kOutsideMugDimensions.count(key)) {
        INFO(kOutsideMugDimensions.at(key));
        CHECK_FALSE(ok);
        // Its model is filled: a flat coffee surface 7 mm below the rim, inside a 4.1 cm
        // cup, is what the sensor sees on top, which is no evidence of an opening
        // (engine/parts/containers.h), so there is no container hypothesis at all.
        CHECK(r.containers.empty());
        bool short_handle = false;
        for (const Hypothesis& h : r.handles)
          short_handle = short_handle ||
                         h.rejection.find("grasp_length = 0.016 m outside") != std::string::npos;
        CHECK(short_handle);
        continue;
      }
      ++checked;
      REQUIRE(r.container != nullptr);
      REQUIRE(r.handle != nullptr);
      CHECK(r.container->grade > 0.5);
      CHECK(r.handle->grade > 0.5);
      // the true parts: the handle is another part, touching the container
      for (int id : r.handle->primitives)
        CHECK(std::find(r.container->primitives.begin(), r.container->primitives.end(), id) ==
              r.container->primitives.end());
      CHECK(connectedSets(r.seg, r.handle->primitives, r.container->primitives, 0.02, true).holds);
    }
  }
  CHECK(checked == 3);  // tsm_mug (stereo), mug_beer, mug_coffee_v1
}

TEST_CASE("real data: bowls, cans and boxes have no handle hypothesis reaching 0.5") {
  int checked = 0;
  for (const std::string set : {"real", "cad"}) {
    for (const auto& row : manifest(kData + "/" + set)) {
      const std::string cat = row.at("category");
      if (cat != "bowl" && cat != "can" && cat != "box") continue;
      const std::string key = set + "/" + row.at("file");
      INFO(key);
      const MugResult r = runMug(kData + "/" + key, row);
      ++checked;
      for (const Hypothesis& h : r.handles) CHECK(h.grade < 0.5);
    }
  }
  CHECK(checked >= 40);
}
