# Enrollment through the command path (ENROLL_* on /command): unit tests of
# the refusals on a bare bus, and runs of follow_short.yaml in
# deterministic mode with a 30-frame capture (2 s at the scenario's 15 Hz
# camera) and one training, a few seconds in Release; those need
# ../shared/data (they skip without).
attendant_test(test_recognition_live_enrollment
  SOURCES
    live_enrollment_test.cpp
  DEPENDS attendant_runtime
  LABELS backend)
