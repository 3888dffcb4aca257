// `fclass scan MESH --out SCAN.pcd ...`: one virtual scan of a mesh file standing on a floor.
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/io/pcd_writer.h"
#include "engine/scanner/mesh_loader.h"
#include "engine/scanner/range_scanner.h"
#include "tools/fclass/commands.h"
#include "tools/fclass/scanner_commands.h"

namespace fclass::cli {

namespace {

struct ScanArgs {
  std::string mesh;
  std::string out;
  std::string sensor = "kinect";
  std::vector<std::string> sensor_fields;
  double azimuth = 30.0;
  double elevation = 30.0;
  std::optional<double> distance;
  std::optional<double> fit;
  std::uint64_t seed = 0;
  bool labels = false;
  std::string mesh_units = "m";
  std::string up_axis = "y";
  bool allow_non_manifold = false;
  bool no_floor = false;
};

void runScan(const ScanArgs& a) {
  MeshLoadOptions load;
  if (a.mesh_units == "m") {
    load.metres_per_unit = 1.0;
  } else if (a.mesh_units == "cm") {
    load.metres_per_unit = 0.01;
  } else if (a.mesh_units == "mm") {
    load.metres_per_unit = 0.001;
  } else {
    throw InputError("--mesh-units: '" + a.mesh_units + "' is not m, cm or mm");
  }
  if (a.up_axis != "y" && a.up_axis != "z") {
    throw InputError("--up-axis: '" + a.up_axis + "' is not y or z");
  }
  load.up_axis = a.up_axis[0];
  load.check.allow_non_manifold = a.allow_non_manifold;

  FloorScanSetup setup;
  setup.sensor = sensorOptions(a.sensor);
  for (const std::string& kv : a.sensor_fields) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos) throw InputError("--sensor-field: '" + kv + "' is not NAME=VALUE");
    setSensorField(setup.sensor, kv.substr(0, eq), kv.substr(eq + 1));
  }
  setup.azimuth_deg = a.azimuth;
  setup.elevation_deg = a.elevation;
  setup.distance_m = a.distance;
  if (a.fit) setup.fit_fraction = *a.fit;
  setup.seed = a.seed;
  setup.labels = a.labels;
  setup.floor = !a.no_floor;
  std::string why;
  if (!setup.IsValid(&why)) throw InputError("scan setup: " + why);

  TriangleMesh mesh = loadMesh(a.mesh, load);
  placeOnFloor(mesh);
  const FloorScan fs = scanOnFloor(mesh, setup);
  writePcd(fs.scan, a.out, a.labels);
  std::cout << "wrote " << a.out << ": " << fs.scan.width << "x" << fs.scan.height << ", "
            << fs.scan.validCount() << " returns, sensor " << a.sensor << ", distance "
            << fs.distance_m << " m\n";
  if (a.labels) {
    std::cout << "labels:";
    for (size_t p = 0; p < fs.part_names.size(); ++p) {
      std::cout << " " << p << "=" << fs.part_names[p];
    }
    std::cout << " (-1 = no return)\n";
  }
}

}  // namespace

void addScanCommand(CLI::App& app) {
  auto args = std::make_shared<ScanArgs>();
  const ScannerCommand& command = scannerCommand("scan");
  CLI::App* cmd = app.add_subcommand(command.name, command.description);
  cmd->add_option("MESH", args->mesh, "mesh file (OBJ, OFF, PLY, STL, glTF, AC3D, ...)")
      ->required();
  cmd->add_option("--out", args->out, "output PCD file (organized, binary_compressed)")->required();
  cmd->add_option("--sensor", args->sensor, "sensor model: kinect (default) or laser");
  cmd->add_option("--sensor-field", args->sensor_fields,
                  "override a sensor parameter, NAME=VALUE (e.g. dropout_rate=0); repeatable");
  cmd->add_option("--azimuth", args->azimuth, "degrees counter-clockwise from +x (default 30)");
  cmd->add_option("--elevation", args->elevation, "degrees above the floor plane (default 30)");
  auto* dist = cmd->add_option("--distance", args->distance, "metres from the object's centre");
  auto* fit = cmd->add_option("--fit", args->fit,
                              "place the sensor so that the object spans this share of the "
                              "image (default 0.5)");
  dist->excludes(fit);
  cmd->add_option("--seed", args->seed, "noise seed; the same seed gives the same file");
  cmd->add_flag("--labels", args->labels, "add a per-point label field: the mesh part hit");
  cmd->add_option("--mesh-units", args->mesh_units, "units of the mesh file: m (default), cm, mm");
  cmd->add_option("--up-axis", args->up_axis, "the mesh's up axis: y (default) or z");
  cmd->add_flag("--allow-non-manifold", args->allow_non_manifold,
                "scan meshes with edges shared by more than two triangles");
  cmd->add_flag("--no-floor", args->no_floor, "leave out the floor plane");
  cmd->callback([args] { runScan(*args); });
}

}  // namespace fclass::cli
