// `fclass segment SCAN [--json] [--ply OUT.ply] [--png OUT.png] [--units m|cm|mm]
// [--up ground|X,Y,Z] [--stride N]`: primitive parts of one scan (DESIGN.md, command line).
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "engine/core/error.h"
#include "engine/io/scan_reader.h"
#include "engine/parts/segment_scan.h"
#include "engine/report/segmentation_json.h"
#include "engine/report/segmentation_ply.h"
#include "engine/report/segmentation_png.h"
#include "engine/report/segmentation_table.h"
#include "tools/fclass/commands.h"
#include "tools/fclass/stride_option.h"

namespace fclass::cli {
namespace {

struct SegmentArgs {
  std::string scan;
  bool json = false;
  std::string ply, png;
  std::string units = "m";
  std::string up = "ground";
  int stride = 1;
};

void runSegment(const SegmentArgs& a) {
  ReadOptions ro;
  ro.units = a.units;
  ro.stride = a.stride;
  SegmentOptions so;
  so.lowlevel.up = parseUpVector(a.up);
  const Scan scan = readScan(a.scan, ro);
  const SegmentedScan seg = segmentScan(scan, so);
  if (!a.ply.empty()) writeSegmentationPly(seg, scan, a.ply);
  if (!a.png.empty()) {
    SegmentationImageOptions io;
    io.title = a.scan.substr(a.scan.find_last_of('/') + 1);
    writeSegmentationPng(seg, scan, a.png, io);
  }
  if (a.json) {
    std::cout << segmentationToJson(seg).dump(2) << "\n";
  } else {
    std::cout << segmentationTable(seg);
  }
}

}  // namespace

void addSegmentCommand(CLI::App& app) {
  auto args = std::make_shared<SegmentArgs>();
  CLI::App* cmd = app.add_subcommand("segment", "primitive parts (sticks, plates) of one scan");
  cmd->add_option("SCAN", args->scan, "scan file (.pcd, .ply, .xyz)")->required();
  cmd->add_flag("--json", args->json, "print the parts, relations, blobs and containers as JSON");
  cmd->add_option("--ply", args->ply, "write the points coloured by part (binary PLY)");
  cmd->add_option("--png", args->png, "write a picture: parts coloured and labelled, ground grey");
  cmd->add_option("--units", args->units, "length unit of the scan file")
      ->check(CLI::IsMember({"m", "cm", "mm"}));
  cmd->add_option("--up", args->up,
                  "'ground' (find the support plane) or X,Y,Z in the sensor frame");
  addStrideOption(*cmd, args->stride);
  cmd->callback([args] { runSegment(*args); });
}

}  // namespace fclass::cli
