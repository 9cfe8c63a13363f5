# Enrollment through the command path (ENROLL_* on /command): unit tests of
# the refusals and of the training worker on a bare bus, and runs of
# follow_short.yaml (30-frame captures, 2 s at its 15 Hz camera) and of
# recognition_crowd.yaml (the face path) in deterministic mode, a few
# seconds each in Release; those need ../shared/data (they skip without).
attendant_test(test_recognition_live_enrollment
  SOURCES
    live_enrollment_test.cpp
    live_enrollment_training_test.cpp
    live_enrollment_face_test.cpp
  DEPENDS attendant_runtime
  LABELS backend)
