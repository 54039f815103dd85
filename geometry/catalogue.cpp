#include "geometry/catalogue.h"

namespace shelfplan {

// Dimensions and masses from the YCB object set table: B. Calli et al., "The YCB Object and
// Model Set: Towards Common Benchmarks for Manipulation Research", ICAR 2015, Table I, as
// recorded in ../shared/DEPENDENCIES.md. Sizes are in mm there, metres here. The mustard
// bottle is approximated by its bounding cuboid.
const std::vector<CatalogueEntry>& catalogue() {
  static const std::vector<CatalogueEntry> entries = {
      {"cracker_box", 3, Primitive::cuboid(0.060, 0.158, 0.210), 0.411},
      {"sugar_box", 4, Primitive::cuboid(0.038, 0.089, 0.175), 0.514},
      {"pudding_box", 8, Primitive::cuboid(0.035, 0.110, 0.089), 0.187},
      {"gelatin_box", 9, Primitive::cuboid(0.028, 0.085, 0.073), 0.097},
      {"potted_meat_can", 10, Primitive::cuboid(0.050, 0.097, 0.082), 0.370},
      {"foam_brick", 61, Primitive::cuboid(0.050, 0.075, 0.050), 0.028},
      {"mustard_bottle", 6, Primitive::cuboid(0.050, 0.085, 0.175), 0.603},
      {"master_chef_can", 2, Primitive::cylinder(0.051, 0.139), 0.414},
      {"tomato_soup_can", 5, Primitive::cylinder(0.033, 0.101), 0.349},
      {"tuna_fish_can", 7, Primitive::cylinder(0.0425, 0.033), 0.171},
  };
  return entries;
}

std::optional<CatalogueEntry> find_catalogue_entry(const std::string& name) {
  for (const auto& e : catalogue())
    if (e.name == name) return e;
  return std::nullopt;
}

std::vector<std::string> catalogue_names() {
  std::vector<std::string> names;
  for (const auto& e : catalogue()) names.push_back(e.name);
  return names;
}

Eigen::Vector3d random_scale(PrimitiveType type, std::mt19937_64& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  const double sx = u(rng), sy = u(rng), sz = u(rng);
  if (type == PrimitiveType::kCylinder) return {sx, sx, sz};
  return {sx, sy, sz};
}

}  // namespace shelfplan
