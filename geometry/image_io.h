#pragma once
// Writers for looking at what the cameras and perception see: PNG depth and label images
// (libpng) and PLY point clouds coloured by segment. Failures are statuses, not exceptions.
#include <string>
#include <vector>

#include "geometry/depth_camera.h"
#include "geometry/segment_label.h"

namespace shelfplan {

struct WriteStatus {
  bool ok = true;
  std::string message;  // why writing failed
};

enum class DepthPngMode {
  kVisual,       // 8-bit grey, near = bright, scaled to the image's depth range; no return = black
  kMillimetres,  // 16-bit grey, depth in millimetres (0 = no return), for tools
};

WriteStatus write_depth_png(const std::string& path, const DepthImage& image,
                            DepthPngMode mode = DepthPngMode::kVisual);
// RGB image of per-pixel labels (label_color), e.g. the ground truth image.label.
WriteStatus write_label_png(const std::string& path, int width, int height,
                            const std::vector<uint8_t>& labels);
// 8-bit RGB image, row-major, 3 bytes per pixel (e.g. sim/frame_renderer.h's shaded frames).
WriteStatus write_rgb_png(const std::string& path, int width, int height,
                          const std::vector<uint8_t>& rgb);

// ASCII PLY with x y z, red green blue from `labels` (label_color) and a `label` property;
// `truth` (optional, same length) adds a `truth` property.
WriteStatus write_ply(const std::string& path, const std::vector<Eigen::Vector3d>& points,
                      const std::vector<SegmentLabel>& labels,
                      const std::vector<SegmentLabel>* truth = nullptr);

}  // namespace shelfplan
