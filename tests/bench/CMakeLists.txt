# attendant_bench: Google Benchmark, JSON output. A benchmark that measures a
# peer library on the same work is named BM_<Name>_Peer beside BM_<Name>.
# The peers here are PCL's particle-filter tracker and ICP; their headers are
# confined to the two bench files that measure them.
find_package(PCL REQUIRED COMPONENTS common kdtree search filters tracking registration)
find_package(OpenMP REQUIRED)

add_executable(attendant_bench
  bench_main.cpp
  bench_bus.cpp
  bench_render.cpp
  bench_sim.cpp
  bench_escort_algorithms.cpp
  bench_escort_perception.cpp
  bench_fetch.cpp
  bench_slam.cpp
  bench_people.cpp
  bench_recognition.cpp
  bench_recognition_person.cpp
  bench_session.cpp)
target_include_directories(attendant_bench SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(attendant_bench PRIVATE
  attendant_runtime attendant_sim_render attendant_control_gait attendant_perception_attitude
  attendant_perception_escort attendant_perception_slammot attendant_perception_people
  attendant_io_importers attendant_recognition attendant_io_session
  pcl_tracking pcl_filters pcl_registration pcl_search pcl_kdtree pcl_common
  OpenMP::OpenMP_CXX z benchmark::benchmark)
target_compile_definitions(attendant_bench PRIVATE ATTENDANT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
