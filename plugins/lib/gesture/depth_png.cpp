// libpng's C interface reports errors by longjmp: the functions that call it hold
// nothing with a destructor across setjmp (the image is created in the caller's object).
#include "depth_png.h"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace irl::gesture {

namespace {

constexpr png_uint_32 kMaxSide = 16384;

struct Message {
  char text[256] = {};
};

void on_error(png_structp png, png_const_charp message) {
  auto* m = static_cast<Message*>(png_get_error_ptr(png));
  std::snprintf(m->text, sizeof m->text, "%s", message);
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

/// Decodes an open PNG file into `out`; false with `message` set on an error.
bool decode(std::FILE* f, Message* message, DepthPng* out) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, message, on_error, on_warning);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_user_limits(png, kMaxSide, kMaxSide);
  png_init_io(png, f);
  png_read_info(png, info);
  const png_uint_32 width = png_get_image_width(png, info);
  const png_uint_32 height = png_get_image_height(png, info);
  out->bit_depth = png_get_bit_depth(png, info);
  out->channels = png_get_color_type(png, info) == PNG_COLOR_TYPE_PALETTE
                      ? 3
                      : static_cast<int>(png_get_channels(png, info));
  if (out->bit_depth == 16 && out->channels == 1) {
    const int passes = png_set_interlace_handling(png);
    png_set_swap(png);  // PNG's samples are big-endian
    png_read_update_info(png, info);
    out->image.create(static_cast<int>(height), static_cast<int>(width), CV_16UC1);
    for (int pass = 0; pass < passes; ++pass)
      for (png_uint_32 y = 0; y < height; ++y)
        png_read_row(png, out->image.ptr(static_cast<int>(y)), nullptr);
    png_read_end(png, nullptr);
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

bool encode(std::FILE* f, const cv::Mat* image) {
  Message message;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &message, on_error, on_warning);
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
  png_init_io(png, f);
  png_set_compression_level(png, 1);  // as OpenCV's default: depth frames are many and large
  png_set_IHDR(png, info, static_cast<png_uint_32>(image->cols), static_cast<png_uint_32>(image->rows), 16,
               PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_set_swap(png);
  for (int y = 0; y < image->rows; ++y) png_write_row(png, image->ptr(y));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

DepthPng read_depth_png(const std::filesystem::path& file) {
  DepthPng out;
  std::FILE* f = std::fopen(file.c_str(), "rb");
  if (f == nullptr) {
    out.error = std::strerror(errno);
    return out;
  }
  unsigned char signature[8] = {};
  out.png = std::fread(signature, 1, sizeof signature, f) == sizeof signature &&
            png_sig_cmp(signature, 0, sizeof signature) == 0;
  if (out.png) {
    std::rewind(f);
    Message message;
    out.read = decode(f, &message, &out);
    if (!out.read) {
      out.error = message.text[0] != '\0' ? message.text : "out of memory";
      out.image.release();
    }
  }
  std::fclose(f);
  return out;
}

bool write_depth_png(const std::filesystem::path& file, const cv::Mat& image) {
  if (image.type() != CV_16UC1 || image.empty()) return false;
  std::FILE* f = std::fopen(file.c_str(), "wb");
  if (f == nullptr) return false;
  const bool written = encode(f, &image);
  return std::fclose(f) == 0 && written;
}

}  // namespace irl::gesture
