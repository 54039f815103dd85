#pragma once
// Readers for the scene sections every problem file shares (schema: problems/README.md).
#include "geometry/scene.h"
#include "geometry/yaml_fields.h"

namespace shelfplan {

Shelf read_shelf(const YamlMap& map);
ObjectSpec read_object(const YamlMap& map);
Placement read_placement(const YamlMap& map, const Primitive& primitive);
// A pose written as {position: [x,y,z], rpy_deg: [r,p,y]} or {position, quaternion: [w,x,y,z]}.
Pose read_pose(const YamlMap& map);

}  // namespace shelfplan
