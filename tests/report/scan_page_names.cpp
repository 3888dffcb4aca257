#include "engine/report/scan_page_names.h"

#include <catch2/catch.hpp>

using fclass::scanPageNames;

TEST_CASE("scan page names come from the manifest's file column, safe and unique") {
  CHECK(scanPageNames({"pcl/tsm_mug.pcd"}) == std::vector<std::string>{"pcl_tsm_mug.pcd"});
  // Leading ./ and ../ say where the manifest is, not which scan: they are dropped.
  CHECK(scanPageNames({"../../data/a b.pcd", "./x/y.ply"}) ==
        std::vector<std::string>{"data_a_b.pcd", "x_y.ply"});
  // A name an earlier row took gets a number, in manifest order.
  CHECK(scanPageNames({"a/b.pcd", "a_b.pcd", "../a/b.pcd"}) ==
        std::vector<std::string>{"a_b.pcd", "a_b.pcd-2", "a_b.pcd-3"});
  CHECK(scanPageNames({""}) == std::vector<std::string>{"scan"});
}
