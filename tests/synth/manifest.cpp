#include "engine/synth/manifest.h"

#include <catch2/catch.hpp>

TEST_CASE("CSV fields are quoted only when needed, notes always") {
  using fclass::synth::csvField;
  CHECK(csvField("chair") == "chair");
  CHECK(csvField("a,b") == "\"a,b\"");
  CHECK(csvField("say \"hi\"") == "\"say \"\"hi\"\"\"");
  CHECK(csvField("x", true) == "\"x\"");
  fclass::synth::ManifestRow row;
  row.file = "chair_000.pcd";
  row.category = "chair";
  row.expected = "chair";
  row.handle_visible = "na";
  row.source = "fclass-synth:chair.yaml";
  row.notes = "seed=1; a=2";
  CHECK(fclass::synth::manifestText({row}) ==
        "file,category,expected,handle_visible,units,up,source,notes\n"
        "chair_000.pcd,chair,chair,na,m,ground,fclass-synth:chair.yaml,\"seed=1; a=2\"\n");
}
