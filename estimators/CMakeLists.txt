# lynxstack::estimators: turntable estimation on Ceres (offline fit, online
# tracker, sensing-log reader). Ceres is linked privately (Debian ships it as
# a static library; the installed package finds it again).
find_package(Ceres REQUIRED)

lynxstack_add_module(NAME estimators
  SOURCES
    turntable_model.cc
    sample_stats.cc
    turntable_fit_options.cc
    on_table.cc
    turntable_fit.cc
    synthetic_log.cc
    cramer_rao.cc
    accuracy_logs.cc
    sensing_log.cc
    track_cost.cc
    turntable_tracker.cc
  PUBLIC lynxstack::core
  PRIVATE Ceres::ceres
  INSTALL_LINK Ceres::ceres)
