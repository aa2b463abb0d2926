// HopSim's own deflate encoder for rendered frames: literals and runs of one
// byte (distance-1 matches, like zlib's Z_RLE strategy), each block with its
// own dynamic Huffman code, in one pass. Output is a zlib stream (RFC 1950).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace hopsim {

// Bytes run_length_deflate can write for `size` input bytes, at most.
std::size_t run_length_deflate_bound(std::size_t size);

// Compresses `data` into `out` (run_length_deflate_bound(data.size()) bytes
// or more); returns the zlib stream's length. Identical input, identical bytes.
std::size_t run_length_deflate(std::span<const std::uint8_t> data, std::uint8_t* out);

}  // namespace hopsim
