#include "engine/io/lzf.h"

#include <algorithm>

namespace fclass {

namespace {
constexpr std::size_t kMaxLiterals = 32;        // per literal run
constexpr std::size_t kMaxDistance = 1 << 13;   // 13 bits of distance, minus one
constexpr std::size_t kMaxMatch = 7 + 255 + 2;  // longest back reference
constexpr int kHashBits = 16;
}  // namespace

std::size_t lzfDecompress(const std::uint8_t* in, std::size_t n_in, std::uint8_t* out,
                          std::size_t n_out) {
  std::size_t ip = 0, op = 0;
  while (ip < n_in) {
    const unsigned c = in[ip++];
    if (c < 32) {
      const std::size_t len = c + 1;
      if (ip + len > n_in || op + len > n_out) return 0;
      std::copy(in + ip, in + ip + len, out + op);
      ip += len;
      op += len;
      continue;
    }
    std::size_t len = c >> 5;
    if (len == 7) {
      if (ip >= n_in) return 0;
      len += in[ip++];
    }
    len += 2;
    if (ip >= n_in) return 0;
    const std::size_t distance = ((c & 31u) << 8) + in[ip++] + 1;
    if (distance > op || op + len > n_out) return 0;
    // Byte by byte: a reference may overlap the bytes it writes (a repeated pattern).
    for (std::size_t k = 0; k < len; ++k, ++op) out[op] = out[op - distance];
  }
  return op;
}

std::vector<std::uint8_t> lzfCompress(const std::uint8_t* in, std::size_t n) {
  std::vector<std::uint8_t> out;
  out.reserve(n + n / 32 + 16);
  std::vector<long> last(std::size_t{1} << kHashBits, -1);  // latest position per hash
  std::size_t literal_start = 0;                            // first unwritten literal
  auto flushLiterals = [&](std::size_t end) {
    while (literal_start < end) {
      const std::size_t len = std::min(kMaxLiterals, end - literal_start);
      out.push_back(static_cast<std::uint8_t>(len - 1));
      out.insert(out.end(), in + literal_start, in + literal_start + len);
      literal_start += len;
    }
  };
  auto hashAt = [&](std::size_t i) {
    const std::uint32_t v =
        (std::uint32_t{in[i]} << 16) | (std::uint32_t{in[i + 1]} << 8) | in[i + 2];
    return (v * 2654435761u) >> (32 - kHashBits);
  };
  std::size_t ip = 0;
  while (ip + 2 < n) {
    const std::uint32_t h = hashAt(ip);
    const long ref = last[h];
    last[h] = static_cast<long>(ip);
    if (ref >= 0 && ip - static_cast<std::size_t>(ref) <= kMaxDistance &&
        std::equal(in + ref, in + ref + 3, in + ip)) {
      const std::size_t max_len = std::min(kMaxMatch, n - ip);
      std::size_t len = 3;
      while (len < max_len && in[static_cast<std::size_t>(ref) + len] == in[ip + len]) ++len;
      flushLiterals(ip);
      const std::size_t distance = ip - static_cast<std::size_t>(ref) - 1, code = len - 2;
      if (code < 7) {
        out.push_back(static_cast<std::uint8_t>((code << 5) | (distance >> 8)));
      } else {
        out.push_back(static_cast<std::uint8_t>((7u << 5) | (distance >> 8)));
        out.push_back(static_cast<std::uint8_t>(code - 7));
      }
      out.push_back(static_cast<std::uint8_t>(distance & 0xff));
      ip += len;
      literal_start = ip;
      continue;
    }
    ++ip;
  }
  flushLiterals(n);
  return out;
}

}  // namespace fclass
