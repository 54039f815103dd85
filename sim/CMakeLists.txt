# sim: Bullet world, Franka Panda model, torque control, IK, skill execution.
shelfplan_add_library(shelfplan_sim
  PUBLIC_DEPS shelfplan_optim
  PRIVATE_DEPS PkgConfig::BULLET64 urdfdom::urdfdom_model Ceres::ceres)
