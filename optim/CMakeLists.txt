# optim: QP problem types, the solver plug-in layer and its backends, HFVC synthesis.
shelfplan_add_library(shelfplan_optim
  PUBLIC_DEPS shelfplan_geometry nlohmann_json::nlohmann_json
  EXCLUDE "/optim/precondition/"
  PRIVATE_DEPS PkgConfig::IPOPT NLopt::nlopt CGAL::CGAL CGAL::Eigen3_support Ceres::ceres
               PkgConfig::CLP Threads::Threads)

# optim/precondition: datasets (HDF5) and the learned precondition model (libtorch) in a target of
# their own, so that only its files pay libtorch's compile time. Its public headers include
# neither torch nor HDF5.
add_subdirectory(precondition)
