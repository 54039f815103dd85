#include "geometry/segment_label.h"

namespace shelfplan {

const char* to_string(SegmentLabel label) {
  switch (label) {
    case SegmentLabel::kNone:
      return "none";
    case SegmentLabel::kObject:
      return "object";
    case SegmentLabel::kFloor:
      return "floor";
    case SegmentLabel::kBack:
      return "back";
    case SegmentLabel::kLeft:
      return "left";
    case SegmentLabel::kRight:
      return "right";
    case SegmentLabel::kTop:
      return "top";
    case SegmentLabel::kRobot:
      return "robot";
    case SegmentLabel::kClutter:
      return "clutter";
  }
  return "?";
}

SegmentLabel label_of_shelf_part(const std::string& name) {
  if (name == "floor") return SegmentLabel::kFloor;
  if (name == "back") return SegmentLabel::kBack;
  if (name == "left") return SegmentLabel::kLeft;
  if (name == "right") return SegmentLabel::kRight;
  if (name == "top") return SegmentLabel::kTop;
  return SegmentLabel::kNone;
}

void label_color(SegmentLabel label, uint8_t rgb[3]) {
  static const uint8_t kColors[kSegmentLabelCount][3] = {
      {0, 0, 0},      {230, 40, 40},  {150, 150, 150}, {60, 110, 230}, {60, 190, 90},
      {230, 190, 40}, {170, 80, 200}, {250, 140, 40},  {255, 255, 255}};
  const int i = static_cast<int>(label);
  for (int c = 0; c < 3; ++c) rgb[c] = kColors[i < kSegmentLabelCount ? i : 0][c];
}

}  // namespace shelfplan
