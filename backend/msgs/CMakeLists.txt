# The message schema: .proto files under proto/ (import root), compiled by
# protoc into the build tree, plus the native structs and their converters.
set(proto_root ${CMAKE_CURRENT_SOURCE_DIR}/proto)
set(proto_out ${CMAKE_CURRENT_BINARY_DIR}/proto)
set(proto_files
    attendant/diagnostics.proto
    attendant/enrollment.proto
    attendant/escort.proto
    attendant/envelope.proto
    attendant/following.proto
    attendant/manipulation.proto
    attendant/operation.proto
    attendant/perception.proto
    attendant/sensors.proto
    attendant/slam.proto
    foxglove/ArrowPrimitive.proto
    foxglove/Color.proto
    foxglove/CompressedImage.proto
    foxglove/CubePrimitive.proto
    foxglove/CylinderPrimitive.proto
    foxglove/FrameTransform.proto
    foxglove/FrameTransforms.proto
    foxglove/Grid.proto
    foxglove/KeyValuePair.proto
    foxglove/LaserScan.proto
    foxglove/LinePrimitive.proto
    foxglove/Log.proto
    foxglove/ModelPrimitive.proto
    foxglove/PackedElementField.proto
    foxglove/Point3.proto
    foxglove/PointCloud.proto
    foxglove/Pose.proto
    foxglove/PoseInFrame.proto
    foxglove/PosesInFrame.proto
    foxglove/Quaternion.proto
    foxglove/RawImage.proto
    foxglove/SceneEntity.proto
    foxglove/SceneEntityDeletion.proto
    foxglove/SceneUpdate.proto
    foxglove/SpherePrimitive.proto
    foxglove/TextPrimitive.proto
    foxglove/TriangleListPrimitive.proto
    foxglove/Vector2.proto
    foxglove/Vector3.proto)

set(proto_sources)
foreach(proto ${proto_files})
  string(REGEX REPLACE "\\.proto$" "" stem ${proto})
  set(outputs ${proto_out}/${stem}.pb.cc ${proto_out}/${stem}.pb.h)
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${proto_out}
    COMMAND protobuf::protoc --proto_path=${proto_root} --cpp_out=${proto_out} ${proto}
    DEPENDS ${proto_root}/${proto} protobuf::protoc
    WORKING_DIRECTORY ${proto_root}
    COMMENT "protoc ${proto}")
  list(APPEND proto_sources ${outputs})
endforeach()

# Generated code is not ours to warn about; it builds without our warning flags.
add_library(attendant_msgs_proto STATIC ${proto_sources})
target_include_directories(attendant_msgs_proto PUBLIC ${proto_out})
target_link_libraries(attendant_msgs_proto PUBLIC protobuf::libprotobuf)
if(ATTENDANT_SANITIZER_FLAGS)
  target_compile_options(attendant_msgs_proto PRIVATE ${ATTENDANT_SANITIZER_FLAGS})
endif()

attendant_module(attendant_msgs
  SOURCES
    geometry_convert.cpp
    sensor_convert.cpp
    operation_convert.cpp
    escort_convert.cpp
    following_convert.cpp
    enrollment_convert.cpp
    manipulation_convert.cpp
    slam_convert.cpp
    topics.cpp
  DEPENDS
    attendant_core attendant_msgs_proto)
