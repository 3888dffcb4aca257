// LZF, the byte-oriented compression of PCD's binary_compressed bodies (the format of
// Marc Lehmann's liblzf, which PCL writes and reads).
//
// A compressed stream is a sequence of runs, each opening with a control byte c:
// c < 32: c + 1 literal bytes follow. Otherwise a back reference: length (c >> 5) + 2
// bytes, or, when c >> 5 is 7, 9 plus the next byte; then the distance back,
// ((c & 31) << 8) + the next byte + 1, counted from the current output end.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fclass {

/// Unpacks `in` (n_in bytes) into `out` (capacity n_out bytes). Returns the number of
/// bytes written, or 0 when the stream is corrupt: a run reaching past the input, past
/// n_out, or back before the output's start.
std::size_t lzfDecompress(const std::uint8_t* in, std::size_t n_in, std::uint8_t* out,
                          std::size_t n_out);

/// Packs `in` (n bytes) greedily: each position's longest match among the earlier
/// position with the same next three bytes (within 8192 bytes back), else a literal.
/// Deterministic; lzfDecompress (and liblzf) restore `in` exactly.
std::vector<std::uint8_t> lzfCompress(const std::uint8_t* in, std::size_t n);

}  // namespace fclass
