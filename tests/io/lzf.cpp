#include "engine/io/lzf.h"

#include <pcl/io/lzf.h>

#include <catch2/catch.hpp>
#include <random>

using fclass::lzfCompress;
using fclass::lzfDecompress;

namespace {

/// Unpacks with our decoder into a buffer of exactly `size` bytes.
std::vector<std::uint8_t> unpack(const std::vector<std::uint8_t>& packed, std::size_t size) {
  std::vector<std::uint8_t> out(size);
  const std::size_t n = lzfDecompress(packed.data(), packed.size(), out.data(), out.size());
  out.resize(n);
  return out;
}

/// Inputs that exercise literals, short and long matches and overlapping references.
std::vector<std::vector<std::uint8_t>> samples() {
  std::mt19937 rng(3);
  std::vector<std::vector<std::uint8_t>> out;
  out.push_back({});
  out.push_back({42});
  out.push_back(std::vector<std::uint8_t>(100000, 7));  // one byte repeated: overlaps
  std::vector<std::uint8_t> noise(5000);
  for (auto& b : noise) b = static_cast<std::uint8_t>(rng());
  out.push_back(noise);  // incompressible: literal runs only
  // Field-major floats of a depth frame: smooth rows with repeats 8 KiB apart and more.
  std::vector<std::uint8_t> floats;
  for (int i = 0; i < 30000; ++i) {
    const float v = 1.0f + 0.001f * static_cast<float>((i % 640) / 3) + (i % 7 == 0 ? 0.5f : 0);
    const auto* b = reinterpret_cast<const std::uint8_t*>(&v);
    floats.insert(floats.end(), b, b + 4);
  }
  out.push_back(floats);
  return out;
}

}  // namespace

TEST_CASE("LZF round trips through our coder and through PCL's", "[io][lzf]") {
  for (const auto& in : samples()) {
    INFO("input of " << in.size() << " bytes");
    const std::vector<std::uint8_t> packed = lzfCompress(in.data(), in.size());
    CHECK(unpack(packed, in.size()) == in);
    if (in.empty()) continue;
    // PCL (liblzf) reads what we write, and we read what it writes.
    std::vector<std::uint8_t> theirs(in.size());
    CHECK(pcl::lzfDecompress(packed.data(), static_cast<unsigned>(packed.size()), theirs.data(),
                             static_cast<unsigned>(theirs.size())) == in.size());
    CHECK(theirs == in);
    std::vector<std::uint8_t> pcl_packed(in.size() * 2 + 64);
    const unsigned n =
        pcl::lzfCompress(in.data(), static_cast<unsigned>(in.size()), pcl_packed.data(),
                         static_cast<unsigned>(pcl_packed.size()));
    REQUIRE(n > 0);
    pcl_packed.resize(n);
    CHECK(unpack(pcl_packed, in.size()) == in);
  }
  // Repetitive data shrinks: 100000 equal bytes take a few hundred long references.
  CHECK(lzfCompress(samples()[2].data(), 100000).size() < 1500);
}

TEST_CASE("corrupt LZF streams unpack to nothing", "[io][lzf]") {
  std::vector<std::uint8_t> out(64);
  SECTION("a literal run longer than the input") {
    const std::vector<std::uint8_t> in = {5, 'a', 'b'};
    CHECK(lzfDecompress(in.data(), in.size(), out.data(), out.size()) == 0);
  }
  SECTION("a reference before the output's start") {
    const std::vector<std::uint8_t> in = {0, 'a', 0x20, 0x05};  // 3 bytes from 6 back
    CHECK(lzfDecompress(in.data(), in.size(), out.data(), out.size()) == 0);
  }
  SECTION("more output than room") {
    const std::vector<std::uint8_t> in = {0, 'a', 0xE0, 0xFF, 0x00};  // 264 bytes of 'a'
    CHECK(lzfDecompress(in.data(), in.size(), out.data(), out.size()) == 0);
    std::vector<std::uint8_t> room(265);
    CHECK(lzfDecompress(in.data(), in.size(), room.data(), room.size()) == 265);
    CHECK(room[264] == 'a');
  }
  SECTION("a reference cut off after its control byte") {
    const std::vector<std::uint8_t> in = {0, 'a', 0x20};
    CHECK(lzfDecompress(in.data(), in.size(), out.data(), out.size()) == 0);
  }
}
