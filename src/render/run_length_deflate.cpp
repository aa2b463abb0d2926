#include "hopsim/render/run_length_deflate.hpp"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <vector>

namespace hopsim {

namespace {

// zlib needs ~9 ns per byte here even in Huffman-only mode, ~8 ms for a
// 640x480 frame, which the frame pipeline cannot afford. Rendered frames
// need little from deflate: after the SUB filter, flat areas are runs of
// one byte and textured areas are small differences. So this encoder emits
// literals and distance-1 runs only (like zlib's Z_RLE strategy), each block
// with its own dynamic Huffman code, in a single pass over the data: about
// three times faster than zlib level 1, files about 15 % larger.

constexpr int kMaxLiteralBits = 15;       // deflate's limit for literal/length codes
constexpr int kMaxCodeLengthBits = 7;     // and for the code-length code
constexpr int kLiteralLengthSymbols = 286;
constexpr int kEndOfBlock = 256;
constexpr int kMinRun = 3;                // deflate's shortest match
constexpr int kMaxRun = 258;              // and its longest
constexpr std::size_t kBlockBytes = 1 << 17;  // input bytes per block: codes adapt to sky vs ground

// Length symbol (257..285), extra bit count and extra value for a match length.
struct LengthCode {
  std::uint16_t symbol;
  std::uint8_t extra_bits;
  std::uint16_t extra_value;
};

constexpr std::array<LengthCode, kMaxRun + 1> make_length_codes() {
  constexpr int base[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                            31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
  constexpr int extra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                             2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
  std::array<LengthCode, kMaxRun + 1> codes{};
  for (int code = 0; code < 29; ++code) {
    const int last = code == 28 ? 258 : base[code] + (1 << extra[code]) - 1;
    for (int length = base[code]; length <= last && length <= kMaxRun; ++length) {
      codes[length] = {static_cast<std::uint16_t>(257 + code),
                       static_cast<std::uint8_t>(extra[code]),
                       static_cast<std::uint16_t>(length - base[code])};
    }
  }
  return codes;
}
constexpr std::array<LengthCode, kMaxRun + 1> kLengthCodes = make_length_codes();

// Deflate's bit order: least significant bit first. Writes into a buffer
// the caller sized for the worst case, so the hot path never reallocates.
// Copy it into a local for hot loops: byte stores through out_ could
// otherwise alias its members and keep them out of registers.
class BitWriter {
 public:
  explicit BitWriter(std::uint8_t* out) : out_(out) {}
  // Branch-free: always stores eight bytes and keeps fewer than eight
  // bits pending (the buffer has eight bytes of slack). Needs bit_count <= 32.
  void put(std::uint32_t value, int bit_count) {
    pending_ |= static_cast<std::uint64_t>(value) << pending_bits_;
    pending_bits_ += bit_count;
    if constexpr (std::endian::native == std::endian::little) {
      std::memcpy(out_, &pending_, 8);
    } else {
      for (int i = 0; i < 8; ++i) out_[i] = static_cast<std::uint8_t>(pending_ >> (8 * i));
    }
    const int whole_bytes = pending_bits_ >> 3;  // at most 4: fewer than 8 + 32 bits pending
    out_ += whole_bytes;
    pending_ >>= 8 * whole_bytes;
    pending_bits_ &= 7;
  }
  // Pads the last byte with zeros; returns the end of the written bytes.
  std::uint8_t* flush() {
    while (pending_bits_ > 0) {
      *out_++ = static_cast<std::uint8_t>(pending_);
      pending_ >>= 8;
      pending_bits_ -= 8;
    }
    pending_ = 0;
    pending_bits_ = 0;
    return out_;
  }

 private:
  std::uint8_t* out_;
  std::uint64_t pending_ = 0;
  int pending_bits_ = 0;
};

// Huffman code lengths limited to max_bits (at most 15); unused symbols get
// 0. Deterministic: ties are broken by symbol number. No allocation: this
// runs for every block.
void build_code_lengths(const std::uint32_t* frequencies, int symbol_count, int max_bits,
                        std::uint8_t* lengths) {
  constexpr int kMaxSymbols = kLiteralLengthSymbols;
  std::fill(lengths, lengths + symbol_count, 0);
  // Used symbols by ascending frequency.
  std::array<std::uint16_t, kMaxSymbols> leaves{};
  int leaf_count = 0;
  for (int symbol = 0; symbol < symbol_count; ++symbol) {
    if (frequencies[symbol] > 0) leaves[leaf_count++] = static_cast<std::uint16_t>(symbol);
  }
  if (leaf_count == 0) return;
  if (leaf_count == 1) {
    // zlib rejects an incomplete code: pair the symbol with an unused one.
    lengths[leaves[0]] = 1;
    lengths[leaves[0] == 0 ? 1 : 0] = 1;
    return;
  }
  std::sort(leaves.begin(), leaves.begin() + leaf_count, [&](std::uint16_t a, std::uint16_t b) {
    return frequencies[a] != frequencies[b] ? frequencies[a] < frequencies[b] : a < b;
  });

  // Two-queue Huffman: leaves are nodes 0..leaf_count-1 in that order;
  // merged nodes follow in the order they are made, which is by weight.
  std::array<std::uint64_t, 2 * kMaxSymbols> weight{};
  std::array<int, 2 * kMaxSymbols> parent{};
  for (int i = 0; i < leaf_count; ++i) weight[i] = frequencies[leaves[i]];
  int next_leaf = 0;
  int next_merged = leaf_count;
  int node_count = leaf_count;
  auto take_smallest = [&] {
    if (next_leaf < leaf_count && (next_merged == node_count || weight[next_leaf] <= weight[next_merged])) {
      return next_leaf++;
    }
    return next_merged++;
  };
  while (node_count < 2 * leaf_count - 1) {
    const int first = take_smallest();
    const int second = take_smallest();
    weight[node_count] = weight[first] + weight[second];
    parent[first] = parent[second] = node_count;
    ++node_count;
  }
  // Depths from the root (the last node) down; parents come after children.
  std::array<int, 2 * kMaxSymbols> depth{};
  int count_by_length[kMaxLiteralBits + 1] = {};
  for (int node = node_count - 2; node >= 0; --node) {
    depth[node] = depth[parent[node]] + 1;
    if (node < leaf_count) ++count_by_length[std::min(depth[node], max_bits)];
  }
  // Codes deeper than max_bits were clamped, which oversubscribes the code
  // space (Kraft sum above 1): lengthen the shortest codes that can give
  // room until it fits exactly.
  std::uint32_t kraft_total = 0;  // in units of 2^-max_bits
  for (int bits = 1; bits <= max_bits; ++bits) {
    kraft_total += static_cast<std::uint32_t>(count_by_length[bits]) << (max_bits - bits);
  }
  while (kraft_total > (1u << max_bits)) {
    --count_by_length[max_bits];
    for (int bits = max_bits - 1; bits > 0; --bits) {
      if (count_by_length[bits] > 0) {
        --count_by_length[bits];
        count_by_length[bits + 1] += 2;
        break;
      }
    }
    --kraft_total;
  }
  // The most frequent symbols get the shortest codes.
  int leaf = leaf_count - 1;
  for (int bits = 1; bits <= max_bits; ++bits) {
    for (int n = 0; n < count_by_length[bits]; ++n) {
      lengths[leaves[leaf--]] = static_cast<std::uint8_t>(bits);
    }
  }
}

// Canonical codes (RFC 1951, 3.2.2), bit-reversed for the LSB-first stream.
void build_codes(const std::uint8_t* lengths, int symbol_count, std::uint16_t* codes) {
  int count_by_length[kMaxLiteralBits + 1] = {};
  for (int symbol = 0; symbol < symbol_count; ++symbol) ++count_by_length[lengths[symbol]];
  count_by_length[0] = 0;
  int next_code[kMaxLiteralBits + 2] = {};
  for (int bits = 1, code = 0; bits <= kMaxLiteralBits; ++bits) {
    code = (code + count_by_length[bits - 1]) << 1;
    next_code[bits] = code;
  }
  for (int symbol = 0; symbol < symbol_count; ++symbol) {
    const int length = lengths[symbol];
    if (length == 0) continue;
    const int code = next_code[length]++;
    int reversed = 0;
    for (int bit = 0; bit < length; ++bit) reversed |= ((code >> bit) & 1) << (length - 1 - bit);
    codes[symbol] = static_cast<std::uint16_t>(reversed);
  }
}

// Byte histogram of data[begin, end) added to `frequencies`. Four tables
// break the store-to-load chains of repeated bytes (long runs of zeros in
// flat areas), which otherwise dominate the encoder's time.
void count_bytes(const std::uint8_t* data, std::size_t begin, std::size_t end,
                 std::uint32_t* frequencies) {
  std::uint32_t tables[4][256] = {};
  std::size_t i = begin;
  for (; i + 4 <= end; i += 4) {
    ++tables[0][data[i]];
    ++tables[1][data[i + 1]];
    ++tables[2][data[i + 2]];
    ++tables[3][data[i + 3]];
  }
  for (; i < end; ++i) ++tables[0][data[i]];
  for (int byte = 0; byte < 256; ++byte) {
    frequencies[byte] += tables[0][byte] + tables[1][byte] + tables[2][byte] + tables[3][byte];
  }
}

// Writes data[begin, end) as one dynamic-Huffman block (RFC 1951, 3.2.7)
// of literals and runs (distance-1 matches repeating the byte before them).
// The code comes from the plain byte histogram, with every length symbol
// given a small weight, so one pass over the data suffices: runs are found
// while writing.
void write_block(BitWriter& stream_bits, const std::uint8_t* data, std::size_t begin,
                 std::size_t end, bool final_block) {
  BitWriter bits = stream_bits;
  std::uint32_t frequencies[kLiteralLengthSymbols] = {};
  count_bytes(data, begin, end, frequencies);
  frequencies[kEndOfBlock] = 1;
  for (int symbol = kEndOfBlock + 1; symbol < kLiteralLengthSymbols; ++symbol) {
    frequencies[symbol] = 1 + static_cast<std::uint32_t>((end - begin) >> 12);
  }
  std::uint8_t literal_lengths[kLiteralLengthSymbols] = {};
  std::uint16_t literal_codes[kLiteralLengthSymbols] = {};
  build_code_lengths(frequencies, kLiteralLengthSymbols, kMaxLiteralBits, literal_lengths);
  build_codes(literal_lengths, kLiteralLengthSymbols, literal_codes);
  // Only distance 1 (code 0) is used; a second 1-bit code keeps the code complete.
  constexpr int kDistanceSymbols = 2;
  const std::uint8_t distance_lengths[kDistanceSymbols] = {1, 1};

  int literal_count = kLiteralLengthSymbols;
  while (literal_count > 257 && literal_lengths[literal_count - 1] == 0) --literal_count;

  // Code lengths of both alphabets, run-length coded with symbols 16, 17, 18.
  std::uint8_t all_lengths[kLiteralLengthSymbols + kDistanceSymbols];
  std::copy(literal_lengths, literal_lengths + literal_count, all_lengths);
  std::copy(distance_lengths, distance_lengths + kDistanceSymbols, all_lengths + literal_count);
  const int all_count = literal_count + kDistanceSymbols;
  struct LengthToken {
    std::uint8_t symbol, extra_bits, extra_value;
  };
  std::vector<LengthToken> length_tokens;
  std::uint32_t length_frequencies[19] = {};
  for (int i = 0; i < all_count;) {
    const std::uint8_t value = all_lengths[i];
    int run = 1;
    while (i + run < all_count && all_lengths[i + run] == value) ++run;
    int left = run;
    if (value == 0) {
      while (left >= 11) {
        const int n = std::min(left, 138);
        length_tokens.push_back({18, 7, static_cast<std::uint8_t>(n - 11)});
        left -= n;
      }
      if (left >= 3) {
        length_tokens.push_back({17, 3, static_cast<std::uint8_t>(left - 3)});
        left = 0;
      }
    } else {
      length_tokens.push_back({value, 0, 0});
      --left;
      while (left >= 3) {
        const int n = std::min(left, 6);
        length_tokens.push_back({16, 2, static_cast<std::uint8_t>(n - 3)});
        left -= n;
      }
    }
    for (; left > 0; --left) length_tokens.push_back({value, 0, 0});
    i += run;
  }
  for (const LengthToken& token : length_tokens) ++length_frequencies[token.symbol];
  std::uint8_t length_code_lengths[19] = {};
  std::uint16_t length_codes[19] = {};
  build_code_lengths(length_frequencies, 19, kMaxCodeLengthBits, length_code_lengths);
  build_codes(length_code_lengths, 19, length_codes);
  constexpr int kLengthCodeOrder[19] = {16, 17, 18, 0, 8,  7, 9,  6, 10, 5,
                                        11, 4,  12, 3, 13, 2, 14, 1, 15};
  int length_code_count = 19;
  while (length_code_count > 4 &&
         length_code_lengths[kLengthCodeOrder[length_code_count - 1]] == 0) {
    --length_code_count;
  }

  bits.put(final_block ? 1 : 0, 1);
  bits.put(2, 2);  // dynamic Huffman
  bits.put(static_cast<std::uint32_t>(literal_count - 257), 5);
  bits.put(kDistanceSymbols - 1, 5);
  bits.put(static_cast<std::uint32_t>(length_code_count - 4), 4);
  for (int i = 0; i < length_code_count; ++i) bits.put(length_code_lengths[kLengthCodeOrder[i]], 3);
  for (const LengthToken& token : length_tokens) {
    bits.put(length_codes[token.symbol], length_code_lengths[token.symbol]);
    if (token.extra_bits > 0) bits.put(token.extra_value, token.extra_bits);
  }
  // Literal codes and lengths packed together: one load per byte.
  std::uint32_t literal_entries[256];
  for (int byte = 0; byte < 256; ++byte) {
    literal_entries[byte] = literal_codes[byte] | static_cast<std::uint32_t>(literal_lengths[byte]) << 16;
  }
  constexpr std::uint32_t kDistanceOneCode = 0;  // canonical: the first of two 1-bit codes
  std::size_t i = begin;
  while (i < end) {
    const std::uint8_t byte = data[i];
    const std::uint32_t entry = literal_entries[byte];
    bits.put(entry & 0xffff, static_cast<int>(entry >> 16));
    ++i;
    // A run needs the next three bytes equal to this one: one 4-byte compare.
    if (i + kMinRun > end) continue;
    std::uint32_t next_four;
    std::memcpy(&next_four, data + i - 1, 4);
    if (next_four != 0x01010101u * byte) continue;
    std::size_t run = kMinRun;
    const std::size_t longest = std::min<std::size_t>(kMaxRun, end - i);
    while (run < longest && data[i + run] == byte) ++run;
    const LengthCode& length = kLengthCodes[run];
    bits.put(literal_codes[length.symbol], literal_lengths[length.symbol]);
    if (length.extra_bits > 0) bits.put(length.extra_value, length.extra_bits);
    bits.put(kDistanceOneCode, 1);
    i += run;
  }
  bits.put(literal_codes[kEndOfBlock], literal_lengths[kEndOfBlock]);
  stream_bits = bits;
}

}  // namespace

std::size_t run_length_deflate_bound(std::size_t size) {
  // 15 bits per literal at worst, plus each block's code tables, the zlib
  // header and checksum, and the bit writer's eight bytes of slack.
  const std::size_t blocks = size / kBlockBytes + 1;
  return 2 + 2 * size + 1024 * blocks + 4 + 8;
}

std::size_t run_length_deflate(std::span<const std::uint8_t> data, std::uint8_t* out) {
  out[0] = 0x78;  // zlib header: deflate with a 32 KiB window,
  out[1] = 0x01;  //   no dictionary, check bits
  BitWriter bits(out + 2);
  const std::size_t size = data.size();
  for (std::size_t begin = 0; begin < size || begin == 0; begin += kBlockBytes) {
    const std::size_t end = std::min(begin + kBlockBytes, size);
    write_block(bits, data.data(), begin, end, end == size);
    if (end == size) break;
  }
  std::uint8_t* stream_end = bits.flush();
  const auto adler = static_cast<std::uint32_t>(
      adler32(adler32(0L, Z_NULL, 0), data.data(), static_cast<uInt>(size)));
  for (int i = 0; i < 4; ++i) stream_end[i] = static_cast<std::uint8_t>(adler >> (24 - 8 * i));
  return static_cast<std::size_t>(stream_end + 4 - out);
}

}  // namespace hopsim
