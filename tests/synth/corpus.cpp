#include "engine/synth/corpus.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "engine/core/error.h"

using namespace fclass::synth;

namespace {

std::string freshDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "fclass_test_corpus" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Recipe bundled(const std::string& name) {
  return loadRecipe(FCLASS_SOURCE_DIR "/tools/recipes/" + name + ".yaml");
}

}  // namespace

TEST_CASE("a corpus is reproducible per recipe and scan, byte for byte") {
  CorpusOptions o;
  o.count = 2;
  o.seed = 7;
  const std::string dir_a = freshDir("a"), dir_b = freshDir("b"), dir_c = freshDir("c");
  o.out_dir = dir_a;
  const auto a = generateCorpus({bundled("mug_cylindrical"), bundled("chair_missing_leg")}, o);
  o.out_dir = dir_b;
  const auto b = generateCorpus({bundled("chair_missing_leg")}, o);
  o.out_dir = dir_c;
  o.seed = 8;
  generateCorpus({bundled("chair_missing_leg")}, o);
  REQUIRE(a.size() == 4);
  REQUIRE(b.size() == 2);
  CHECK(a[0].row.file == "mug_cylindrical_000.pcd");
  CHECK(a[3].row.file == "chair_missing_leg_001.pcd");
  CHECK(a[2].row.category == "chair_missing_leg");
  CHECK(a[2].row.expected == "none");
  CHECK(a[2].row.handle_visible == "na");
  CHECK(a[2].row.source == "fclass-synth:chair_missing_leg.yaml");
  CHECK((a[0].row.handle_visible == "yes" || a[0].row.handle_visible == "no"));
  CHECK(a[0].row.notes.find("parts=0:body 1:handle 2:floor") != std::string::npos);
  CHECK(a[3].row.notes == b[1].row.notes);
  // The same recipe, seed and index give the same bytes whatever else is in the run ...
  const std::string bytes = slurp(dir_a + "/chair_missing_leg_001.pcd");
  CHECK(bytes.size() > 10000);
  CHECK(bytes == slurp(dir_b + "/chair_missing_leg_001.pcd"));
  // ... and another seed gives another scan.
  CHECK(bytes != slurp(dir_c + "/chair_missing_leg_001.pcd"));
  CHECK(slurp(dir_a + "/chair_missing_leg_000.pcd") != bytes);
}

TEST_CASE("generated scans are organized Kinect frames with part labels") {
  CorpusOptions o;
  o.count = 1;
  o.out_dir = freshDir("labels");
  int seen = 0;
  o.on_scan = [&seen](const ManifestRow& row, const fclass::Scan& scan) {
    CHECK(row.file == "chair_missing_leg_000.pcd");
    CHECK(scan.width == 640);
    CHECK(scan.labels.size() == scan.points.size());
    ++seen;
  };
  const auto scans = generateCorpus({bundled("chair_missing_leg")}, o);
  REQUIRE(scans.size() == 1);
  CHECK(seen == 1);
  pcl::PCLPointCloud2 cloud;
  REQUIRE(pcl::io::loadPCDFile(o.out_dir + "/chair_missing_leg_000.pcd", cloud) == 0);
  CHECK(cloud.width == 640);
  CHECK(cloud.height == 480);
  REQUIRE(cloud.fields.size() == 4);
  REQUIRE(cloud.fields[3].name == "label");
  // parts=0:top 1:leg_1 2:leg_2 3:leg_3 4:back 5:floor: leg_0 is the missing one.
  CHECK(scans[0].row.notes.find("parts=0:top 1:leg_1 2:leg_2 3:leg_3 4:back 5:floor") !=
        std::string::npos);
  std::vector<int> count(7, 0);
  for (size_t i = 0; i < 640 * 480; ++i) {
    std::int32_t label;
    std::memcpy(&label, cloud.data.data() + i * cloud.point_step + cloud.fields[3].offset, 4);
    REQUIRE(label >= -1);
    REQUIRE(label <= 5);
    ++count[static_cast<size_t>(label + 1)];
  }
  CHECK(count[1] > 500);    // top
  CHECK(count[5] > 200);    // back
  CHECK(count[6] > 10000);  // floor
}

TEST_CASE("clutter sticks are added to every scan, where the sensor sees them") {
  CorpusOptions o;
  o.count = 1;
  o.clutter = 6;
  o.out_dir = freshDir("clutter");
  // Labels 2..7 are the sticks (0 body, 1 handle, 8 floor).
  std::vector<int> hits(9, 0);
  o.on_scan = [&hits](const ManifestRow&, const fclass::Scan& scan) {
    for (std::int32_t l : scan.labels) {
      if (l >= 0 && l < 9) ++hits[static_cast<size_t>(l)];
    }
  };
  const auto scans = generateCorpus({bundled("mug_cylindrical")}, o);
  int sticks_seen = 0;
  for (int k = 2; k <= 7; ++k) sticks_seen += hits[static_cast<size_t>(k)] >= 30;
  CHECK(sticks_seen == 6);
  REQUIRE(scans.size() == 1);
  CHECK(scans[0].row.notes.find("clutter=6") != std::string::npos);
  CHECK(scans[0].row.notes.find(
            "2:stick_0 3:stick_1 4:stick_2 5:stick_3 6:stick_4 7:stick_5 8:floor") !=
        std::string::npos);
}

TEST_CASE("a clutter series sees the same object: scans differ only where sticks are") {
  // The same chair with 0, 3 and 8 sticks: wherever neither scan sees a stick, the two
  // scans have the same point (same view, same noise).
  std::vector<fclass::Scan> series;
  for (int n : {0, 3, 8}) {
    CorpusOptions o;
    o.count = 1;
    o.clutter = n;
    o.out_dir = freshDir("series_" + std::to_string(n));
    o.on_scan = [&series](const ManifestRow&, const fclass::Scan& scan) { series.push_back(scan); };
    generateCorpus({bundled("chair_four_legs")}, o);
  }
  REQUIRE(series.size() == 3);
  // The chair's parts come first, then the sticks, then the floor: the clean scan's
  // largest label is its floor, the first stick's label in the others.
  int first_stick = 0;
  for (std::int32_t l : series[0].labels) first_stick = std::max(first_stick, int(l));
  const int sticks[] = {0, 3, 8};
  auto isStick = [&](size_t k, size_t i) {
    return series[k].labels[i] >= first_stick && series[k].labels[i] < first_stick + sticks[k];
  };
  // A ray that grazes a stick is dropped (a hole, no label): such holes must lie next to
  // pixels of that stick.
  auto nearStick = [&](size_t k, size_t i) {
    const int w = series[k].width, h = series[k].height;
    const int u = int(i) % w, v = int(i) / w;
    for (int dv = -2; dv <= 2; ++dv)
      for (int du = -2; du <= 2; ++du) {
        const int uu = u + du, vv = v + dv;
        if (uu >= 0 && vv >= 0 && uu < w && vv < h && isStick(k, size_t(vv) * w + uu)) return true;
      }
    return false;
  };
  size_t compared = 0, differ = 0, stick_pixels = 0, grazing = 0;
  for (size_t k = 1; k < 3; ++k) {
    for (size_t i = 0; i < series[0].points.size(); ++i) {
      if (isStick(k, i) || isStick(k - 1, i)) {
        ++stick_pixels;
        continue;
      }
      const Eigen::Vector3f& a = series[k - 1].points[i];
      const Eigen::Vector3f& b = series[k].points[i];
      const bool hole_a = a.array().isNaN().all(), hole_b = b.array().isNaN().all();
      if (hole_a != hole_b) {
        const bool grazed = hole_b ? nearStick(k, i) : nearStick(k - 1, i);
        CHECK(grazed);
        ++grazing;
        continue;
      }
      ++compared;
      differ += (hole_a || a == b) ? 0 : 1;
    }
  }
  CHECK(compared > 500000);
  CHECK(stick_pixels > 1000);
  CHECK(differ == 0);
  CHECK(grazing < stick_pixels / 10);
}

TEST_CASE("bad corpus options are input errors") {
  CorpusOptions o;
  o.out_dir = "/nonexistent_fclass_out";
  CHECK_THROWS_WITH(generateCorpus({}, o),
                    "/nonexistent_fclass_out: output directory does not exist");
  o.out_dir = freshDir("bad");
  o.count = 0;
  CHECK_THROWS_WITH(generateCorpus({}, o), "count = 0 must be in [1, 100000]");
  o.count = 1;
  o.sensor = "sonar";
  CHECK_THROWS_WITH(generateCorpus({}, o), "unknown sensor 'sonar' (known: kinect, laser)");
  o.sensor.reset();
  o.distance_m = 0.2;
  CHECK_THROWS_WITH(generateCorpus({}, o), "distance = 0.200 m must be in [0.5, 10.0] m");
}

TEST_CASE("a corpus at a given distance sees the same views from that range") {
  CorpusOptions o;
  o.count = 2;
  o.seed = 3;
  o.out_dir = freshDir("framed");
  const auto framed = generateCorpus({bundled("chair_four_legs")}, o);
  o.out_dir = freshDir("far");
  o.distance_m = 3.5;
  const auto far = generateCorpus({bundled("chair_four_legs")}, o);
  REQUIRE(far.size() == 2);
  for (size_t k = 0; k < far.size(); ++k) {
    const std::string& notes = far[k].row.notes;
    CHECK(notes.find("; dist_m=3.5000;") != std::string::npos);
    // Azimuth, elevation and the chair's parameters are those of the framed run.
    const auto view = [](const std::string& n) {
      return n.substr(n.find("azimuth="), n.find("; fit=") - n.find("azimuth="));
    };
    CHECK(view(notes) == view(framed[k].row.notes));
    CHECK(notes.substr(notes.find("; parts=")) ==
          framed[k].row.notes.substr(framed[k].row.notes.find("; parts=")));
    CHECK(framed[k].row.notes.find("; dist_m=3.5000;") == std::string::npos);
  }
}
