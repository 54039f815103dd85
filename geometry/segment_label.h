#pragma once
// Segment labels of points in depth images and clouds: ground truth from the renderer and
// estimates from perception use the same values.
#include <cstdint>
#include <string>

namespace shelfplan {

enum class SegmentLabel : uint8_t {
  kNone = 0,  // no return / not assigned
  kObject = 1,
  kFloor = 2,
  kBack = 3,
  kLeft = 4,
  kRight = 5,
  kTop = 6,
  kRobot = 7,
  kClutter = 8,  // perception: neither a shelf plane nor the object (edges, stray points)
};
inline constexpr int kSegmentLabelCount = 9;

const char* to_string(SegmentLabel label);
// "floor", "back", "left", "right", "top" (shelf plane / slab names) to their label; kNone
// for anything else.
SegmentLabel label_of_shelf_part(const std::string& name);
// A display colour (RGB) per label for PLY and PNG output.
void label_color(SegmentLabel label, uint8_t rgb[3]);
// True for floor and walls.
inline bool is_shelf_label(SegmentLabel l) {
  return l >= SegmentLabel::kFloor && l <= SegmentLabel::kTop;
}

}  // namespace shelfplan
