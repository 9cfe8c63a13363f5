# Tests of attendant_recognition: unit tests on synthetic data, and
# evaluations on the real ORL faces and UTKinect skeletons (skipped when
# ../shared/data is absent).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

attendant_test(test_recognition
  SOURCES
    verification_metrics_test.cpp
    list_file_test.cpp
    utkinect_reader_test.cpp
    body_features_test.cpp
    svm_classifier_test.cpp
    body_evaluation_test.cpp
    face_detector_test.cpp
    face_recognizer_test.cpp
    face_evaluation_test.cpp
    dress_colour_test.cpp
    fuzzy_fusion_test.cpp
    eval_cli_test.cpp
    online_recognition_scorer_test.cpp
  DEPENDS
    attendant_recognition opencv_core opencv_imgproc opencv_imgcodecs
    nlohmann_json::nlohmann_json
  LABELS backend)
# The CLI test runs the real executable.
add_dependencies(test_recognition attendant-eval)
target_compile_definitions(test_recognition PRIVATE
  ATTENDANT_EVAL_BINARY="$<TARGET_FILE:attendant-eval>")

# attendant-eval recognition on sessions/scenarios/recognition_crowd.yaml:
# the whole pipeline with the camera rendered at 30 Hz for 40 s of simulated
# time, too long for the sanitizer pass (label "backend"); run in the Release
# pass. Needs ../shared/data (skips without).
attendant_test(test_recognition_scenario
  SOURCES
    recognition_scenario_cli_test.cpp
  DEPENDS nlohmann_json::nlohmann_json
  LABELS scenario)
add_dependencies(test_recognition_scenario attendant-eval)
target_compile_definitions(test_recognition_scenario PRIVATE
  ATTENDANT_EVAL_BINARY="$<TARGET_FILE:attendant-eval>")

add_subdirectory(enrollment)
add_subdirectory(stage)
