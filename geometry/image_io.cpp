#include "geometry/image_io.h"

#include <png.h>

#include <algorithm>
#include <cstdio>

#include "geometry/atomic_file.h"

namespace shelfplan {

namespace {

// Writes rows of `channels` x `bit_depth` samples; 16-bit samples are big-endian in `data`.
WriteStatus write_png(const std::string& path, int width, int height, int channels, int bit_depth,
                      const std::vector<uint8_t>& data) {
  // Written under a temporary name and renamed on success: a failed or interrupted write never
  // leaves a truncated PNG under the real name.
  AtomicFile f(path);
  if (!f.ok()) return {false, "cannot write " + path + ": " + f.error()};
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return {false, "libpng: png_create_write_struct failed"};
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return {false, "libpng: png_create_info_struct failed"};
  }
  // libpng reports errors by longjmp; nothing with a destructor is created after this point.
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return {false, "libpng: error while writing " + path};
  }
  png_init_io(png, f.get());
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height),
               bit_depth, channels == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  const size_t row_bytes = static_cast<size_t>(width) * channels * (bit_depth / 8);
  for (int v = 0; v < height; ++v)
    png_write_row(png, const_cast<png_bytep>(data.data() + v * row_bytes));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (!f.commit()) return {false, f.error()};
  return {};
}

}  // namespace

WriteStatus write_rgb_png(const std::string& path, int width, int height,
                          const std::vector<uint8_t>& rgb) {
  if (width <= 0 || height <= 0 || rgb.size() != static_cast<size_t>(width) * height * 3)
    return {false, "RGB image size does not match its width and height"};
  return write_png(path, width, height, 3, 8, rgb);
}

WriteStatus write_depth_png(const std::string& path, const DepthImage& image, DepthPngMode mode) {
  const int w = image.width(), h = image.height();
  const size_t n = static_cast<size_t>(w) * h;
  if (image.depth.size() != n) return {false, "depth image size does not match its camera"};
  if (mode == DepthPngMode::kMillimetres) {
    std::vector<uint8_t> data(2 * n);
    for (size_t k = 0; k < n; ++k) {
      const double mm = std::clamp(std::round(image.depth[k] * 1000.0), 0.0, 65535.0);
      const auto v = static_cast<uint16_t>(mm);
      data[2 * k] = static_cast<uint8_t>(v >> 8);
      data[2 * k + 1] = static_cast<uint8_t>(v & 0xff);
    }
    return write_png(path, w, h, 1, 16, data);
  }
  float lo = 1e30f, hi = 0;
  for (float z : image.depth)
    if (z > 0) lo = std::min(lo, z), hi = std::max(hi, z);
  std::vector<uint8_t> data(n, 0);
  const float range = std::max(hi - lo, 1e-6f);
  for (size_t k = 0; k < n; ++k) {
    if (image.depth[k] <= 0) continue;
    // Near = bright; 30..255 so that the farthest return is still distinct from "no return".
    data[k] = static_cast<uint8_t>(255.0f - 225.0f * (image.depth[k] - lo) / range);
  }
  return write_png(path, w, h, 1, 8, data);
}

WriteStatus write_label_png(const std::string& path, int width, int height,
                            const std::vector<uint8_t>& labels) {
  const size_t n = static_cast<size_t>(width) * height;
  if (labels.size() != n) return {false, "label image size mismatch"};
  std::vector<uint8_t> data(3 * n);
  for (size_t k = 0; k < n; ++k) label_color(static_cast<SegmentLabel>(labels[k]), &data[3 * k]);
  return write_png(path, width, height, 3, 8, data);
}

WriteStatus write_ply(const std::string& path, const std::vector<Eigen::Vector3d>& points,
                      const std::vector<SegmentLabel>& labels,
                      const std::vector<SegmentLabel>* truth) {
  if (labels.size() != points.size() || (truth && truth->size() != points.size()))
    return {false, "PLY: labels and points differ in length"};
  AtomicFile f(path);  // temporary name + rename, as the PNGs
  if (!f.ok()) return {false, "cannot write " + path + ": " + f.error()};
  std::fprintf(f.get(),
               "ply\nformat ascii 1.0\ncomment shelfplan perception cloud, coloured by segment\n"
               "element vertex %zu\nproperty float x\nproperty float y\nproperty float z\n"
               "property uchar red\nproperty uchar green\nproperty uchar blue\n"
               "property uchar label\n%send_header\n",
               points.size(), truth ? "property uchar truth\n" : "");
  for (size_t i = 0; i < points.size(); ++i) {
    uint8_t rgb[3];
    label_color(labels[i], rgb);
    std::fprintf(f.get(), "%.5f %.5f %.5f %u %u %u %u", points[i].x(), points[i].y(), points[i].z(),
                 rgb[0], rgb[1], rgb[2], static_cast<unsigned>(labels[i]));
    if (truth) std::fprintf(f.get(), " %u", static_cast<unsigned>((*truth)[i]));
    std::fputc('\n', f.get());
  }
  if (!f.commit()) return {false, f.error()};
  return {};
}

}  // namespace shelfplan
