# Enrollment: the per-user model (face, body size, dress), the enrollment
# procedure with its quality checks, and the SQLite enrollment store.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)

attendant_module(attendant_recognition_enrollment
  SOURCES
    background_set.cpp
    upper_body_recognizer.cpp
    user_model.cpp
    person_observation.cpp
    enrollment_session.cpp
    enrollment_store.cpp
    stored_user_model.cpp
  DEPENDS
    attendant_recognition opencv_core opencv_imgproc opencv_imgcodecs PkgConfig::SQLITE3)
