#pragma once
// YCB objects approximated by primitives.
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "geometry/primitive.h"

namespace shelfplan {

struct CatalogueEntry {
  std::string name;  // e.g. "gelatin_box"
  int ycb_id = 0;    // YCB object number
  Primitive primitive;
  double mass = 0.1;  // kg
};

const std::vector<CatalogueEntry>& catalogue();
std::optional<CatalogueEntry> find_catalogue_entry(const std::string& name);
std::vector<std::string> catalogue_names();

// Non-uniform scale, each axis uniform in [lo, hi] (the reference uses [0.6, 1.3]); a
// cylinder gets one factor for its diameter and one for its height.
Eigen::Vector3d random_scale(PrimitiveType type, std::mt19937_64& rng, double lo = 0.6,
                             double hi = 1.3);

}  // namespace shelfplan
