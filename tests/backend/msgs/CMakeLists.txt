attendant_test(test_msgs
  SOURCES
    convert_test.cpp
    escort_convert_test.cpp
    enrollment_convert_test.cpp
    following_convert_test.cpp
    manipulation_convert_test.cpp
    topics_test.cpp
  DEPENDS attendant_msgs
  LABELS backend)
