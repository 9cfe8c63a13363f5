# The recognition stage: every tracked skeleton, every camera frame, through
# the three modalities and the fuzzy fusion.
attendant_module(attendant_recognition_stage
  SOURCES
    live_enrollment.cpp
    model_training_job.cpp
    person_scorer.cpp
    recognition_stage.cpp
  DEPENDS
    attendant_recognition_enrollment attendant_runtime_base)
