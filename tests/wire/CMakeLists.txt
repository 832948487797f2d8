# cosim::wire: round trip of every message, rejection of invalid ones, transport timeouts and size limits.
cosim_add_test(NAME test_wire_codec SOURCES test_codec.cpp sample_messages.cpp LIBS cosim::wire cosim::wire_proto LABELS unit TIMEOUT 30)
cosim_add_test(NAME test_wire_channel SOURCES test_channel.cpp sample_messages.cpp LIBS cosim::wire cppzmq
  LABELS unit TIMEOUT 60)
