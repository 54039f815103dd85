// PNG frames of executions: rendered views show the robot, shelf and object, and the files
// written for a log decode back to the frames.
#include <gtest/gtest.h>
#include <png.h>

#include <unistd.h>

#include <filesystem>

#include "sim/frame_renderer.h"
#include "sim/standard_scenes.h"

namespace shelfplan {
namespace {

// Number of pixels of `img` with exactly this colour.
int64_t count_colour(const FrameImage& img, uint8_t r, uint8_t g, uint8_t b) {
  int64_t n = 0;
  for (size_t k = 0; k + 2 < img.rgb.size(); k += 3)
    n += img.rgb[k] == r && img.rgb[k + 1] == g && img.rgb[k + 2] == b;
  return n;
}

TEST(FrameRenderer, ViewsShowShelfObjectAndRobot) {
  const WorldSpec spec = push_box_world_spec();
  World w(spec);
  FrameOptions o;
  const std::vector<Camera> cams =
      default_frame_cameras(spec.shelf, spec.object_pose.translation(), o.width, o.height);
  ASSERT_EQ(cams.size(), 2u);
  LogRow row = log_row_of(w, "test");
  const FrameImage img = render_frame(spec, w.model(), row, &spec.object_pose, cams, o);
  EXPECT_EQ(img.width, 2 * o.width);
  EXPECT_EQ(img.height, o.height);
  // Most of each view is the shelf's inside.
  EXPECT_GT(img.foreground_pixels, img.width * img.height / 2);
  // Each label shows up in shaded tones of its colour: count pixels whose hue matches.
  int64_t object = 0, robot = 0;
  for (size_t k = 0; k + 2 < img.rgb.size(); k += 3) {
    const int r = img.rgb[k], g = img.rgb[k + 1], b = img.rgb[k + 2];
    if (r > 2 * g + 10 && r > 2 * b + 10) ++object;  // object red (230, 40, 40)
    if (r == g && g == b && r > 60) ++robot;         // robot grey
  }
  EXPECT_GT(object, 200);
  EXPECT_GT(robot, 200);
  // The subgoal outline is drawn (it coincides with the object here).
  EXPECT_GT(count_colour(img, 60, 230, 90), 50);
  // Without the object and with the robot elsewhere, the picture changes.
  row.object.translation().y() += 0.15;
  const FrameImage moved = render_frame(spec, w.model(), row, nullptr, cams, o);
  int64_t changed = 0;
  for (size_t k = 0; k < img.rgb.size(); ++k) changed += img.rgb[k] != moved.rgb[k];
  EXPECT_GT(changed, 1000);
}

TEST(FrameRenderer, WritesDecodableFramesOfALog) {
  const WorldSpec spec = push_box_world_spec();
  World w(spec);
  ExecutionLog log;
  for (int k = 0; k < 120; ++k) {
    w.step();  // the unpowered arm sags: frames differ
    if (k % 10 == 0) log.rows.push_back(log_row_of(w, "test"));
  }
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("shelfplan_frames_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  FrameOptions o;
  o.width = 160;
  o.height = 120;
  o.period_s = 0.05;
  const FrameWriteResult r = write_execution_frames(spec, w.model(), log, nullptr, dir.string(), o);
  ASSERT_TRUE(r.status.ok) << r.status.message;
  // Rows at 1, 11, ..., 111 ms: frames at 1, 51, 101 ms and the last row.
  ASSERT_EQ(r.files.size(), 4u);
  for (const std::string& f : r.files) {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    ASSERT_TRUE(png_image_begin_read_from_file(&image, f.c_str())) << f;
    EXPECT_EQ(image.width, 2u * o.width);
    EXPECT_EQ(image.height, static_cast<unsigned>(o.height));
    image.format = PNG_FORMAT_RGB;
    std::vector<uint8_t> px(PNG_IMAGE_SIZE(image));
    ASSERT_TRUE(png_image_finish_read(&image, nullptr, px.data(), 0, nullptr)) << f;
    int64_t lit = 0;
    for (size_t k = 0; k + 2 < px.size(); k += 3) lit += px[k] + px[k + 1] + px[k + 2] > 150;
    EXPECT_GT(lit, static_cast<int64_t>(px.size() / 3 / 4)) << f;
  }
  ExecutionLog empty;
  EXPECT_FALSE(write_execution_frames(spec, w.model(), empty, nullptr, dir.string(), o).status.ok);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace shelfplan
