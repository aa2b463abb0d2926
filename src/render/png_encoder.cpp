#include "hopsim/render/png_encoder.hpp"

#include <libdeflate.h>

#include <algorithm>
#include <cstring>
#include <new>

#include "hopsim/io/atomic_file.hpp"
#include "hopsim/render/png_image.hpp"

namespace hopsim {

namespace {

// libdeflate's fastest level. Measured in render_bench against HopSim's own
// run-length deflate (dropped: 40 % larger files than zlib level 6, where
// this level is 13 % larger) and zlib (level 1: twice the time, larger files).
constexpr int kLibdeflateLevel = 1;

void put_big_endian(std::uint8_t* out, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) out[i] = static_cast<std::uint8_t>(value >> (24 - 8 * i));
}

// Writes a chunk whose data is already in place at out + 8; returns its end.
std::uint8_t* finish_chunk(std::uint8_t* out, const char (&type)[5], std::size_t size) {
  put_big_endian(out, static_cast<std::uint32_t>(size));
  std::memcpy(out + 4, type, 4);
  put_big_endian(out + 8 + size, libdeflate_crc32(0, out + 4, size + 4));
  return out + 12 + size;
}

}  // namespace

void PngEncoder::CompressorDeleter::operator()(libdeflate_compressor* compressor) const {
  libdeflate_free_compressor(compressor);
}

PngEncoder::PngEncoder() : compressor_(libdeflate_alloc_compressor(kLibdeflateLevel)) {
  if (compressor_ == nullptr) throw std::bad_alloc();
}

PngEncoder::~PngEncoder() = default;
PngEncoder::PngEncoder(PngEncoder&&) noexcept = default;
PngEncoder& PngEncoder::operator=(PngEncoder&&) noexcept = default;

std::span<const std::uint8_t> PngEncoder::encode(int width, int height,
                                                 std::span<const std::uint8_t> rgb) {
  check_rgb_image("PngEncoder::encode", width, height, rgb);
  const std::size_t row_bytes = static_cast<std::size_t>(width) * 3;
  // Scanlines with the SUB filter: each byte minus the same channel of the
  // pixel to its left. Flat areas become runs of zeros, textures small numbers.
  filtered_.resize(static_cast<std::size_t>(height) * (row_bytes + 1));
  const std::uint8_t* const pixels = rgb.data();  // locals, so the loop can vectorise
  std::uint8_t* const filtered = filtered_.data();
  for (int row = 0; row < height; ++row) {
    const std::uint8_t* in = pixels + static_cast<std::size_t>(row) * row_bytes;
    std::uint8_t* out = filtered + static_cast<std::size_t>(row) * (row_bytes + 1);
    out[0] = 1;  // filter type SUB
    for (std::size_t i = 0; i < std::min<std::size_t>(3, row_bytes); ++i) out[i + 1] = in[i];
    for (std::size_t i = 3; i < row_bytes; ++i) {
      out[i + 1] = static_cast<std::uint8_t>(in[i] - in[i - 3]);
    }
  }

  const std::size_t stream_bound = libdeflate_zlib_compress_bound(compressor_.get(), filtered_.size());
  constexpr std::size_t kHeadBytes = 8 + 25 + 8;  // signature, IHDR chunk, IDAT length and type
  constexpr std::size_t kTailBytes = 4 + 12;      // IDAT CRC, IEND chunk
  file_.resize(kHeadBytes + stream_bound + kTailBytes);

  std::uint8_t* const file = file_.data();
  constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::memcpy(file, kSignature, 8);
  std::uint8_t* header = file + 8;
  put_big_endian(header + 8, static_cast<std::uint32_t>(width));
  put_big_endian(header + 12, static_cast<std::uint32_t>(height));
  const std::uint8_t format[5] = {8, 2, 0, 0, 0};  // 8-bit RGB, deflate, adaptive filters, no interlace
  std::memcpy(header + 16, format, 5);
  std::uint8_t* const idat = finish_chunk(header, "IHDR", 13);

  std::uint8_t* const stream = idat + 8;
  // A zlib stream (header, deflate, Adler-32), as PNG's IDAT data must be.
  const std::size_t stream_size = libdeflate_zlib_compress(
      compressor_.get(), filtered_.data(), filtered_.size(), stream, stream_bound);
  std::uint8_t* const iend = finish_chunk(idat, "IDAT", stream_size);
  std::uint8_t* const file_end = finish_chunk(iend, "IEND", 0);
  return {file, static_cast<std::size_t>(file_end - file)};
}

void PngEncoder::write(const std::string& path, int width, int height,
                       std::span<const std::uint8_t> rgb) {
  check_rgb_image(path, width, height, rgb);
  write_file_atomically(path, encode(width, height, rgb));
}

}  // namespace hopsim
