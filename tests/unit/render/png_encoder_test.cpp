#include "hopsim/render/png_encoder.hpp"

#include <gtest/gtest.h>
#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace hopsim {
namespace {

struct Decoded {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
};

// libpng's own decoder, from memory.
Decoded decode_with_libpng(std::span<const std::uint8_t> file) {
  png_image decoder;
  std::memset(&decoder, 0, sizeof decoder);
  decoder.version = PNG_IMAGE_VERSION;
  Decoded decoded;
  if (!png_image_begin_read_from_memory(&decoder, file.data(), file.size())) {
    ADD_FAILURE() << "libpng: " << decoder.message;
    return decoded;
  }
  decoder.format = PNG_FORMAT_RGB;
  decoded.width = static_cast<int>(decoder.width);
  decoded.height = static_cast<int>(decoder.height);
  decoded.rgb.resize(PNG_IMAGE_SIZE(decoder));
  if (!png_image_finish_read(&decoder, nullptr, decoded.rgb.data(), 0, nullptr)) {
    ADD_FAILURE() << "libpng: " << decoder.message;
  }
  png_image_free(&decoder);
  return decoded;
}

std::uint32_t big_endian(const std::uint8_t* bytes) {
  return std::uint32_t{bytes[0]} << 24 | std::uint32_t{bytes[1]} << 16 | std::uint32_t{bytes[2]} << 8 | bytes[3];
}

std::vector<std::uint8_t> noise(std::size_t size, unsigned seed) {
  std::mt19937 random(seed);
  std::vector<std::uint8_t> bytes(size);
  for (auto& byte : bytes) byte = static_cast<std::uint8_t>(random());
  return bytes;
}

class PngEncoderTest : public ::testing::Test {
 protected:
  void expect_round_trip(int width, int height, const std::vector<std::uint8_t>& rgb, const char* what) {
    const std::span<const std::uint8_t> file = encoder_.encode(width, height, rgb);
    const Decoded back = decode_with_libpng(file);
    EXPECT_EQ(back.width, width) << what;
    EXPECT_EQ(back.height, height) << what;
    EXPECT_TRUE(back.rgb == rgb) << what << " " << width << "x" << height;
  }
  PngEncoder encoder_;
};

TEST_F(PngEncoderTest, LibpngDecodesExactlyWhatWasEncoded) {
  for (auto [width, height] : {std::pair{1, 1}, {3, 7}, {640, 480}, {999, 2}, {2, 999}}) {
    const std::size_t size = static_cast<std::size_t>(width) * height * 3;
    const std::vector<std::uint8_t> random_bytes = noise(size, 7);
    expect_round_trip(width, height, random_bytes, "noise");
    std::vector<std::uint8_t> runs = random_bytes;  // long runs, short runs, runs across rows
    for (std::size_t i = 0; i < size; ++i) {
      if ((i / 700) % 3 != 0 || i % 5 == 0) runs[i] = 7;
    }
    expect_round_trip(width, height, runs, "runs");
    expect_round_trip(width, height, std::vector<std::uint8_t>(size, 0), "zeros");
    expect_round_trip(width, height, std::vector<std::uint8_t>(size, 255), "ones");
  }
  // Bytes with Fibonacci-like frequencies make Huffman codes deeper than
  // deflate's 15-bit limit, exercising the length limiting.
  std::vector<std::uint8_t> skewed;
  long a = 1, b = 1;
  for (int symbol = 0; symbol < 24 && skewed.size() < 512 * 512 * 3; ++symbol) {
    for (long n = 0; n < a && skewed.size() < 512 * 512 * 3; ++n) skewed.push_back(symbol * 10);
    std::tie(a, b) = std::pair{b, a + b};
  }
  skewed.resize(512 * 512 * 3, 250);
  std::shuffle(skewed.begin(), skewed.end(), std::mt19937(11));
  for (std::size_t row = 0; row < 512; ++row) {  // undo the SUB filter: these are the filtered bytes
    for (std::size_t i = 3; i < 512 * 3; ++i) {
      skewed[row * 512 * 3 + i] = static_cast<std::uint8_t>(skewed[row * 512 * 3 + i] + skewed[row * 512 * 3 + i - 3]);
    }
  }
  expect_round_trip(512, 512, skewed, "skewed");
}

TEST_F(PngEncoderTest, WritesAValidChunkSequence) {
  const std::vector<std::uint8_t> rgb = noise(40 * 30 * 3, 5);
  const std::span<const std::uint8_t> file = encoder_.encode(40, 30, rgb);
  constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  ASSERT_GT(file.size(), 8u);
  EXPECT_EQ(std::memcmp(file.data(), kSignature, 8), 0);
  std::vector<std::string> types;
  std::size_t at = 8;
  while (at + 12 <= file.size()) {
    const std::uint32_t length = big_endian(&file[at]);
    ASSERT_LE(at + 12 + length, file.size());
    const std::string type(reinterpret_cast<const char*>(&file[at + 4]), 4);
    types.push_back(type);
    const auto crc = static_cast<std::uint32_t>(crc32(0, &file[at + 4], length + 4));
    EXPECT_EQ(big_endian(&file[at + 8 + length]), crc) << type;
    if (type == "IHDR") {
      EXPECT_EQ(big_endian(&file[at + 8]), 40u);
      EXPECT_EQ(big_endian(&file[at + 12]), 30u);
      EXPECT_EQ(file[at + 16], 8);  // bits per channel
      EXPECT_EQ(file[at + 17], 2);  // RGB
    }
    at += 12 + length;
  }
  EXPECT_EQ(at, file.size());
  EXPECT_EQ(types, (std::vector<std::string>{"IHDR", "IDAT", "IEND"}));
}

TEST_F(PngEncoderTest, IdenticalPixelsGiveIdenticalBytesAcrossEncodersAndSizes) {
  const std::vector<std::uint8_t> small = noise(8 * 8 * 3, 1), large = noise(300 * 200 * 3, 2);
  const auto first = std::vector<std::uint8_t>(encoder_.encode(8, 8, small).begin(),
                                               encoder_.encode(8, 8, small).end());
  encoder_.encode(300, 200, large);  // scratch memory grows, then is reused
  const std::span<const std::uint8_t> again = encoder_.encode(8, 8, small);
  EXPECT_TRUE(std::equal(again.begin(), again.end(), first.begin(), first.end()));
  PngEncoder other;
  const std::span<const std::uint8_t> fresh = other.encode(8, 8, small);
  EXPECT_TRUE(std::equal(fresh.begin(), fresh.end(), first.begin(), first.end()));
}

TEST_F(PngEncoderTest, RejectsASizeThatDoesNotMatchThePixels) {
  const std::vector<std::uint8_t> rgb(16 * 16 * 3, 0);
  EXPECT_THROW(encoder_.encode(16, 15, rgb), std::invalid_argument);
  EXPECT_THROW(encoder_.encode(0, 16, {}), std::invalid_argument);
  EXPECT_THROW(encoder_.encode(-16, -16, rgb), std::invalid_argument);
}

}  // namespace
}  // namespace hopsim
