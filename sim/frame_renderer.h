#pragma once
// PNG frames of an execution, for a person to see what happened: the shelf, the object and the
// robot's collision shapes ray cast through the Embree cameras (geometry/raycast_scene.h) and
// shaded by surface normal, from two viewpoints side by side. Overlays: the subgoal's outline
// (green), the contact force of the F/T reading at the TCP (yellow line, force on the hand),
// and a bar along the bottom whose length is that force's magnitude (ticks every newton).
//
// Frames are rendered afterwards from an ExecutionLog, so recording them costs the simulation
// nothing but the log rows.
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/depth_camera.h"
#include "geometry/image_io.h"
#include "sim/skill_options.h"
#include "sim/world.h"

namespace shelfplan {

struct FrameOptions {
  double period_s = 0.05;         // simulated time between frames (log rows in between are skipped)
  int width = 320, height = 240;  // per view
  double force_scale = 0.02;      // m of force line per newton
  double force_bar_pixels_per_newton = 10;
  // Empty: default_frame_cameras() of the world's shelf, aimed at the object's start.
  std::vector<Camera> cameras;
};

// Two views through the open front, from the right and from the left, above the floor and
// under the top slab, aimed at `target` (world).
std::vector<Camera> default_frame_cameras(const Shelf& shelf, const Eigen::Vector3d& target,
                                          int width, int height);

struct FrameImage {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // row-major, 3 bytes per pixel
  // Pixels that are not background: a cheap check that something was drawn.
  int64_t foreground_pixels = 0;
};

// The state of one log row (robot configuration, object pose, F/T) seen by every camera,
// views side by side. `subgoal` may be null.
FrameImage render_frame(const WorldSpec& spec, const RobotModel& model, const LogRow& row,
                        const Pose* subgoal, const std::vector<Camera>& cameras,
                        const FrameOptions& options);

struct FrameWriteResult {
  WriteStatus status;
  std::vector<std::string> files;  // frame_00000.png, ... in time order
};

// A log row of the world's current state (for a frame of a skill that never stepped, e.g. one
// that found no approach).
LogRow log_row_of(const World& world, const std::string& phase);

// Writes one frame per `options.period_s` of the log into `directory` (which must exist).
FrameWriteResult write_execution_frames(const WorldSpec& spec, const RobotModel& model,
                                        const ExecutionLog& log, const Pose* subgoal,
                                        const std::string& directory,
                                        const FrameOptions& options = {});

}  // namespace shelfplan
