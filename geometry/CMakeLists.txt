# geometry: SE(3), primitives, catalogue, shelf, collision (FCL), cameras (Embree), perception.
shelfplan_add_library(shelfplan_geometry
  PUBLIC_DEPS Eigen3::Eigen yaml-cpp
  PRIVATE_DEPS fcl embree Ceres::ceres CGAL::CGAL CGAL::Eigen3_support PNG::PNG)
