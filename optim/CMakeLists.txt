# optim: QP problem types, the solver plug-in layer and its backends, HFVC synthesis.
shelfplan_add_library(shelfplan_optim
  PUBLIC_DEPS shelfplan_geometry nlohmann_json::nlohmann_json
  PRIVATE_DEPS PkgConfig::IPOPT NLopt::nlopt CGAL::CGAL CGAL::Eigen3_support Ceres::ceres
               PkgConfig::CLP Threads::Threads)
