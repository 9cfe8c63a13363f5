# attendant_recognition: face, body-size and dress-colour modalities, fuzzy
# fusion and the verification metrics used to evaluate them (thesis ch. 2).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs objdetect face)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FUZZYLITE REQUIRED IMPORTED_TARGET fuzzylite)
# libsvm ships no CMake config: header <libsvm/svm.h>, library libsvm.so.
find_path(LIBSVM_INCLUDE_DIR libsvm/svm.h REQUIRED)
find_library(LIBSVM_LIBRARY NAMES svm REQUIRED)

attendant_module(attendant_recognition
  SOURCES
    eval/verification_metrics.cpp
    eval/list_file.cpp
    eval/verification_report.cpp
    eval/face_evaluation.cpp
    eval/body_evaluation.cpp
    eval/body_grid_search.cpp
    eval/online_recognition_scorer.cpp
    face/cascade_locator.cpp
    face/face_detector.cpp
    face/face_preprocessor.cpp
    face/face_recognizer.cpp
    body/utkinect_reader.cpp
    body/body_features.cpp
    body/min_max_scaler.cpp
    body/model_codec.cpp
    body/platt_scaling.cpp
    body/svm_classifier.cpp
    body/svm_grid_search.cpp
    body/skeleton_quality.cpp
    body/body_recognizer.cpp
    dress/dress_colour_features.cpp
    dress/image_view.cpp
    fusion/fll_locator.cpp
    fusion/rule_marginalizer.cpp
    fusion/fuzzy_fusion.cpp
  DEPENDS
    attendant_core attendant_msgs
    opencv_core opencv_imgproc opencv_imgcodecs opencv_objdetect opencv_face
    PkgConfig::FUZZYLITE ${LIBSVM_LIBRARY})
target_include_directories(attendant_recognition SYSTEM PRIVATE ${LIBSVM_INCLUDE_DIR})
# Where the fusion rule base lives in the source tree (an override is
# possible at run time, see fusion/fll_locator.h).
target_compile_definitions(attendant_recognition PRIVATE
  ATTENDANT_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources")

# Enrollment (store, procedure, per-user model) and the pipeline stage.
add_subdirectory(enrollment)
add_subdirectory(stage)
