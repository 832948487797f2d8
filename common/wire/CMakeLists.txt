# cosim::wire — common/proto/cosim.proto (the whole contract between processes), its value types, and the
# ZeroMQ transport with timeouts, size limits and validation. Protobuf stays private to this library.
set(COSIM_PROTO_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../proto")
set(COSIM_PROTO_OUT "${CMAKE_CURRENT_BINARY_DIR}/proto")
file(MAKE_DIRECTORY "${COSIM_PROTO_OUT}")  # protobuf_generate needs it to exist

add_library(cosim_wire STATIC
  src/codec.cpp
  src/channel.cpp
  src/solver_server.cpp
  src/socket_folder.cpp
  src/curve.cpp
  src/zap_handler.cpp
  "${COSIM_PROTO_DIR}/cosim.proto")
add_library(cosim::wire ALIAS cosim_wire)
protobuf_generate(TARGET cosim_wire LANGUAGE cpp
  IMPORT_DIRS "${COSIM_PROTO_DIR}" PROTOC_OUT_DIR "${COSIM_PROTO_OUT}" APPEND_PATH)
target_include_directories(cosim_wire
  PUBLIC include
  PRIVATE "${COSIM_PROTO_OUT}")
target_link_libraries(cosim_wire
  PUBLIC Eigen3::Eigen
  PRIVATE cppzmq protobuf::libprotobuf cosim::scenario Threads::Threads cosim::options)

# For tests that craft raw Envelopes (wrong counts, wrong versions): the generated header, nothing else.
add_library(cosim_wire_proto INTERFACE)
add_library(cosim::wire_proto ALIAS cosim_wire_proto)
target_include_directories(cosim_wire_proto INTERFACE "${COSIM_PROTO_OUT}")
target_link_libraries(cosim_wire_proto INTERFACE cosim_wire protobuf::libprotobuf)
