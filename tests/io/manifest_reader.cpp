#include "engine/io/manifest_reader.h"

#include <unistd.h>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "engine/core/error.h"

namespace fs = std::filesystem;

namespace {
std::string writeTemp(const std::string& name, const std::string& text) {
  const fs::path dir =
      fs::temp_directory_path() / ("fclass_test_manifest_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}
}  // namespace

TEST_CASE("a manifest is read with RFC 4180 quoting, columns by name") {
  const std::string path =
      writeTemp("m.csv",
                "file,category,expected,handle_visible,units,up,source,notes\n"
                "mosd/a.pcd,mug,mug,yes,m,ground,src,\"handle left, \"\"big\"\"\"\n"
                "bunny/b.pcd,bunny,none,na,m,\"0,1,0\",src,\"two\nlines\"\r\n"
                "\n"
                "short.pcd,box,none\n");
  const fclass::Manifest m = fclass::readManifest(path, {"file", "expected"});
  CHECK(m.columns.size() == 8);
  REQUIRE(m.rows.size() == 3);
  CHECK(m.rows[0].get("notes") == "handle left, \"big\"");
  CHECK(m.rows[0].line == 2);
  CHECK(m.rows[1].get("up") == "0,1,0");
  CHECK(m.rows[1].get("notes") == "two\nlines");
  CHECK(m.rows[2].line == 6);
  CHECK(m.rows[2].get("units", "m") == "m");  // missing trailing columns fall back
  CHECK(m.folder == fs::path(path).parent_path().string());
}

TEST_CASE("manifest errors name the file and the place") {
  const std::string no_col = writeTemp("n.csv", "name,expected\na.pcd,mug\n");
  CHECK_THROWS_WITH(fclass::readManifest(no_col, {"file", "expected"}),
                    no_col + ":1:1: the header has no column 'file'");
  const std::string open = writeTemp("o.csv", "file,expected\na.pcd,\"mug\n");
  CHECK_THROWS_WITH(fclass::readManifest(open, {"file"}), open + ":2:7: unterminated quoted field");
  const std::string wide = writeTemp("w.csv", "file,expected\na.pcd,mug,extra\n");
  CHECK_THROWS_WITH(fclass::readManifest(wide, {"file"}),
                    wide + ":2:1: row has 3 fields; the header has 2");
  CHECK_THROWS_AS(fclass::readManifest("/nonexistent/m.csv", {"file"}), fclass::InputError);
}
