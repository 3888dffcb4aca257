#include "engine/synth/corpus.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "engine/core/error.h"
#include "engine/io/pcd_writer.h"
#include "engine/scanner/mesh_check.h"
#include "engine/scanner/range_scanner.h"
#include "engine/synth/clutter.h"

namespace fclass::synth {

namespace {

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string fixed(double v, int digits) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(digits);
  os << v;
  return os.str();
}

}  // namespace

std::vector<CorpusScan> generateCorpus(const std::vector<Recipe>& recipes,
                                       const CorpusOptions& options) {
  std::error_code ec;
  if (!std::filesystem::is_directory(options.out_dir, ec)) {
    throw InputError(options.out_dir + ": output directory does not exist");
  }
  if (options.count && (*options.count < 1 || *options.count > 100000)) {
    throw InputError("count = " + std::to_string(*options.count) + " must be in [1, 100000]");
  }
  if (options.clutter < 0 || options.clutter > 1000) {
    throw InputError("clutter = " + std::to_string(options.clutter) + " must be in [0, 1000]");
  }
  if (options.sensor) sensorOptions(*options.sensor);  // throws for an unknown id
  if (options.distance_m &&
      !(*options.distance_m >= kMinCorpusDistance && *options.distance_m <= kMaxCorpusDistance)) {
    throw InputError("distance = " + fixed(*options.distance_m, 3) + " m must be in [" +
                     fixed(kMinCorpusDistance, 1) + ", " + fixed(kMaxCorpusDistance, 1) + "] m");
  }
  int total = 0;
  for (const Recipe& r : recipes) total += options.count ? *options.count : r.count;

  std::vector<CorpusScan> out;
  for (const Recipe& recipe : recipes) {
    const Generator* gen = generators().find(recipe.generator);
    if (gen == nullptr) throw InputError(recipe.file + ": unknown generator " + recipe.generator);
    const std::string sensor_id = options.sensor ? *options.sensor : recipe.sensor;
    const int n = options.count ? *options.count : recipe.count;
    const std::uint64_t recipe_seed = deriveSeed(options.seed, fnv1a(recipe.name));
    for (int k = 0; k < n; ++k) {
      const std::uint64_t seed = deriveSeed(recipe_seed, static_cast<std::uint64_t>(k));
      Rng param_rng(deriveSeed(seed, 0)), view_rng(deriveSeed(seed, 1));
      const ParamSet params = sampleParams(recipe, *gen, param_rng);
      TriangleMesh mesh;
      try {
        mesh = gen->build(params);
      } catch (const InputError& e) {
        throw InputError(recipe.file + ": " + e.what() + " (drawn: " + params.str() + ")");
      }
      checkMesh(mesh, recipe.file + " (generated mesh)");
      placeOnFloor(mesh);
      // The view is framed on the object alone, so that a clutter series (the same
      // object with 0, 1, 2, ... sticks) sees the object the same way at every step.
      const Eigen::AlignedBox3d subject = mesh.bounds();
      FloorScanSetup setup;
      setup.sensor = sensorOptions(sensor_id);
      setup.azimuth_deg = recipe.azimuth_deg.sample(view_rng);
      setup.elevation_deg = recipe.elevation_deg.sample(view_rng);
      setup.fit_fraction = recipe.fit.sample(view_rng);  // drawn either way: same views
      setup.distance_m = options.distance_m;
      setup.seed = deriveSeed(seed, 3);
      setup.labels = true;  // needed for handle_visible even when not written
      if (options.clutter > 0) {
        ClutterOptions clutter;
        clutter.count = options.clutter;
        const double distance = setup.distance_m
                                    ? *setup.distance_m
                                    : fitDistance(subject, setup.azimuth_deg, setup.elevation_deg,
                                                  setup.sensor, setup.fit_fraction);
        ClutterView view{
            orbitPose(subject.center(), setup.azimuth_deg, setup.elevation_deg, distance),
            setup.sensor};
        try {
          addClutterSticks(mesh, subject, clutter, deriveSeed(seed, 2), view);
        } catch (const InputError& e) {
          throw InputError(recipe.file + " (scan " + std::to_string(k) + "): " + e.what());
        }
      }
      const FloorScan fs = scanOnFloor(mesh, setup, subject);

      char name[32];
      std::snprintf(name, sizeof name, "_%03d.pcd", k);
      CorpusScan item;
      ManifestRow& row = item.row;
      row.file = recipe.name + name;
      row.category = recipe.category;
      row.expected = recipe.expected;
      row.handle_visible = "na";
      if (!recipe.visible_part.empty()) {
        int hits = 0;
        for (size_t p = 0; p < fs.part_names.size(); ++p) {
          if (fs.part_names[p] != recipe.visible_part) continue;
          for (std::int32_t l : fs.scan.labels) hits += l == static_cast<std::int32_t>(p);
        }
        row.handle_visible = hits >= 30 ? "yes" : "no";
      }
      row.source = "fclass-synth:" + std::filesystem::path(recipe.file).filename().string();
      std::string parts;
      for (size_t p = 0; p < fs.part_names.size(); ++p) {
        parts += (p ? " " : "") + std::to_string(p) + ":" + fs.part_names[p];
      }
      row.notes =
          "seed=" + std::to_string(seed) + "; generator=" + recipe.generator +
          "; sensor=" + sensor_id + "; azimuth=" + fixed(setup.azimuth_deg, 2) +
          "; elevation=" + fixed(setup.elevation_deg, 2) + "; fit=" + fixed(setup.fit_fraction, 3) +
          "; dist_m=" + fixed(fs.distance_m, 4) + "; clutter=" + std::to_string(options.clutter) +
          "; labels=" + (options.labels ? "yes" : "no") + "; parts=" + parts + "; " + params.str();
      if (!recipe.notes.empty()) row.notes += "; " + recipe.notes;
      writePcd(fs.scan, (std::filesystem::path(options.out_dir) / row.file).string(),
               options.labels);
      if (options.on_scan) options.on_scan(row, fs.scan);
      out.push_back(std::move(item));
      if (options.progress) {
        options.progress(static_cast<int>(out.size()), total, out.back().row.file);
      }
    }
  }
  return out;
}

}  // namespace fclass::synth
