#include "hopsim/render/png_image.hpp"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "hopsim/core/errors.hpp"
#include "hopsim/io/atomic_file.hpp"
#include "hopsim/render/png_encoder.hpp"

namespace hopsim {

namespace {

// Where libpng's callbacks report to. Plain data only: libpng unwinds errors
// with longjmp, which must not skip C++ destructors.
struct PngWriteTarget {
  std::FILE* file = nullptr;
  int write_errno = 0;   // errno of the first failed fwrite, 0 if none
  char message[200]{};   // libpng's error text
};

extern "C" void on_png_write_error(png_structp png, png_const_charp message) {
  auto* target = static_cast<PngWriteTarget*>(png_get_error_ptr(png));
  std::snprintf(target->message, sizeof target->message, "%s", message);
  png_longjmp(png, 1);
}

extern "C" void on_png_warning(png_structp, png_const_charp) {}

extern "C" void on_png_write(png_structp png, png_bytep data, png_size_t length) {
  auto* target = static_cast<PngWriteTarget*>(png_get_io_ptr(png));
  if (std::fwrite(data, 1, length, target->file) != length) {
    target->write_errno = errno;
    png_error(png, "write failed");
  }
}

extern "C" void on_png_flush(png_structp) {}

// Returns false with `target` describing the failure. Only trivially
// destructible locals live here, so libpng's longjmp is safe. Used for
// PngCompression::Small, where size matters more than time.
bool encode_png_small(PngWriteTarget& target, int width, int height, const std::uint8_t* rgb) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &target, on_png_write_error,
                                            on_png_warning);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, &target, on_png_write, on_png_flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 9);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_ALL_FILTERS);
  png_write_info(png, info);
  const std::size_t row_bytes = static_cast<std::size_t>(width) * 3;
  for (int row = 0; row < height; ++row) {
    png_write_row(png, rgb + static_cast<std::size_t>(row) * row_bytes);
  }
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void check_rgb_image(const std::string& what, int width, int height,
                     std::span<const std::uint8_t> rgb) {
  if (width <= 0 || height <= 0 ||
      rgb.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3) {
    throw std::invalid_argument(what + ": " + std::to_string(rgb.size()) + " bytes is not a " +
                                std::to_string(width) + "x" + std::to_string(height) +
                                " RGB image");
  }
}

void write_png(const std::string& path, int width, int height,
               std::span<const std::uint8_t> rgb, PngCompression compression) {
  if (compression == PngCompression::Fast) {
    PngEncoder().write(path, width, height, rgb);
    return;
  }
  check_rgb_image(path, width, height, rgb);
  AtomicOutputFile file(path);  // removes its temporary unless committed
  PngWriteTarget target;
  target.file = file.stream();
  if (!encode_png_small(target, width, height, rgb.data())) {
    const std::string reason =
        target.write_errno != 0 ? std::generic_category().message(target.write_errno)
        : target.message[0] != '\0' ? std::string("libpng: ") + target.message
                                    : std::string("libpng: out of memory");
    throw EnvironmentError(path + ": cannot write: " + reason);
  }
  file.commit();  // a full disk shows here at the latest
}

void write_png(const std::string& path, const RgbImage& image, PngCompression compression) {
  write_png(path, image.width, image.height, image.pixels, compression);
}

RgbImage read_png(const std::string& path) {
  // libpng's simplified API handles every colour type and reports errors
  // through the image's message instead of longjmp.
  png_image decoder;
  std::memset(&decoder, 0, sizeof decoder);
  decoder.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&decoder, path.c_str())) {
    const std::string reason = std::filesystem::exists(path) ? decoder.message
                                                             : "no such file";
    png_image_free(&decoder);
    throw EnvironmentError(path + ": cannot read PNG: " + reason);
  }
  decoder.format = PNG_FORMAT_RGB;
  RgbImage image;
  image.width = static_cast<int>(decoder.width);
  image.height = static_cast<int>(decoder.height);
  image.pixels.resize(PNG_IMAGE_SIZE(decoder));
  // Alpha (if any) is composited over black: textures and frames are opaque.
  if (!png_image_finish_read(&decoder, nullptr, image.pixels.data(), 0, nullptr)) {
    const std::string reason = decoder.message;
    png_image_free(&decoder);
    throw EnvironmentError(path + ": cannot read PNG: " + reason);
  }
  return image;
}

}  // namespace hopsim
