# Escort perception of seed 000 (sections IV, V): visual obstacle, grip-bar particle filter,
# face particle filter, gestures from 3D feature points, and the stage that runs them on
# the head camera's frames.
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
# PCL's Euclidean clustering finds objects on the floor. Its template is
# compiled in (floor_object_detector.cpp) rather than linked from
# libpcl_segmentation: that library pulls in libpcl_ml, which exports its own
# copy of libsvm's C functions (svm_train, svm_predict_values) with another
# struct layout, and they would replace the real libsvm's that the body-size
# SVM links (seen: garbage svm_model fields under ASan).
find_package(PCL REQUIRED COMPONENTS common kdtree search)
# The bar model is compiled in, so executables run from any directory.
set(escort_embedded_sources "")
attendant_embed_resource(escort_embedded_sources wheelchairGripBarModel
                         ${PROJECT_SOURCE_DIR}/resources/models/wheelchair_grip_bar.yaml)
attendant_module(attendant_perception_escort
  SOURCES
    rgbd_geometry.cpp
    visual_obstacle_detector.cpp
    wheelchair_model.cpp
    bar_particle_filter.cpp
    face_particle_filter.cpp
    gesture_recognizer.cpp
    floor_object_detector.cpp
    escort_perception_stage.cpp
    ${escort_embedded_sources}
  DEPENDS attendant_core attendant_msgs attendant_runtime_base Eigen3::Eigen opencv_core
          opencv_imgproc pcl_search pcl_kdtree pcl_common)
target_include_directories(attendant_perception_escort SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
