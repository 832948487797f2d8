// parse_endpoint: the three ZeroMQ transports, accepted and rejected spellings.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "cosim/scenario/endpoint.hpp"

namespace cosim::scenario {
namespace {

TEST(Endpoint, Transports) {
  const Endpoint ipc = parse_endpoint("ipc:///tmp/cosim.sock");
  EXPECT_EQ(ipc.transport, EndpointTransport::ipc);
  EXPECT_EQ(ipc.address, "/tmp/cosim.sock");
  EXPECT_EQ(ipc.port, 0);
  EXPECT_EQ(ipc.uri, "ipc:///tmp/cosim.sock");

  const Endpoint tcp = parse_endpoint("tcp://*:65535");
  EXPECT_EQ(tcp.transport, EndpointTransport::tcp);
  EXPECT_EQ(tcp.address, "*");
  EXPECT_EQ(tcp.port, 65535);

  const Endpoint ipv6 = parse_endpoint("tcp://[::1]:1");
  EXPECT_EQ(ipv6.address, "[::1]");
  EXPECT_EQ(ipv6.port, 1);

  const Endpoint inproc = parse_endpoint("inproc://dem");
  EXPECT_EQ(inproc.transport, EndpointTransport::inproc);
  EXPECT_EQ(inproc.address, "dem");
}

TEST(Endpoint, Rejected) {
  for (const char* bad : {"", "localhost:5555", "tcp://:5555", "tcp://host:0", "tcp://host:65536", "tcp://host:55a",
                          "tcp://::1:5555", "tcp://host:", "inproc://", "ipc://", "http://x:80"}) {
    EXPECT_THROW((void)parse_endpoint(bad), std::invalid_argument) << bad;
  }
}

TEST(Endpoint, IpcPathsFitAUnixSocketAddress) {
  EXPECT_NO_THROW((void)parse_endpoint("ipc://" + std::string(107, 'a')));
  EXPECT_THROW((void)parse_endpoint("ipc://" + std::string(108, 'a')), std::invalid_argument);
}

}  // namespace
}  // namespace cosim::scenario
