attendant_test(test_recognition_enrollment
  SOURCES
    enrollment_store_test.cpp
    stored_user_model_test.cpp
  DEPENDS attendant_recognition_enrollment
  LABELS backend)
