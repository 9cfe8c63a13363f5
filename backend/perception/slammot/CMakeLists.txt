# SLAMMOT front end: occupancy-grid mapping, scan matching, localisation in a
# saved map, moving-object candidates (DESIGN.md section 6); trajectory errors
# and simulated odometry noise for evaluating it.
attendant_module(attendant_perception_slammot
  SOURCES
    likelihood_field.cpp
    map_io.cpp
    moving_object_detector.cpp
    occupancy_grid.cpp
    odometry_noise.cpp
    scan_matcher.cpp
    slammot.cpp
    trajectory_error.cpp
  DEPENDS attendant_core attendant_msgs Eigen3::Eigen)
add_subdirectory(stage)
