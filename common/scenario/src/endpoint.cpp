// ZeroMQ endpoint parsing: ipc://<path>, tcp://<host>:<port>, inproc://<name>.
#include "cosim/scenario/endpoint.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>

#include <charconv>
#include <stdexcept>
#include <string>

namespace cosim::scenario {

namespace {

constexpr std::size_t kMaxIpcPath = 107;
constexpr std::string_view kExpected = "expected ipc://<path>, tcp://<host>:<port> or inproc://<name>";

[[noreturn]] void reject(std::string_view uri, std::string_view why) {
  throw std::invalid_argument("cannot parse endpoint '" + std::string(uri) + "': " + std::string(why));
}

}  // namespace

Endpoint parse_endpoint(std::string_view uri) {
  const std::size_t separator = uri.find("://");
  if (separator == std::string_view::npos) reject(uri, kExpected);
  const std::string_view scheme = uri.substr(0, separator);
  const std::string_view rest = uri.substr(separator + 3);

  Endpoint endpoint;
  endpoint.uri = std::string(uri);
  if (scheme == "ipc" || scheme == "inproc") {
    endpoint.transport = scheme == "ipc" ? EndpointTransport::ipc : EndpointTransport::inproc;
    if (rest.empty()) reject(uri, scheme == "ipc" ? "the ipc path is empty" : "the inproc name is empty");
    // An ipc endpoint is a Unix socket: its path must fit sockaddr_un::sun_path (108 bytes with the NUL on Linux).
    if (scheme == "ipc" && rest.size() > kMaxIpcPath) {
      reject(uri, "the ipc path has " + std::to_string(rest.size()) + " characters, more than the " +
                      std::to_string(kMaxIpcPath) + " a Unix socket path can hold");
    }
    endpoint.address = std::string(rest);
    return endpoint;
  }
  if (scheme != "tcp") reject(uri, "unknown transport '" + std::string(scheme) + "'; " + std::string(kExpected));

  endpoint.transport = EndpointTransport::tcp;
  const std::size_t colon = rest.rfind(':');
  if (colon == std::string_view::npos) reject(uri, "missing ':<port>'; expected tcp://<host>:<port>");
  const std::string_view host = rest.substr(0, colon);
  const std::string_view port_text = rest.substr(colon + 1);
  const bool bracketed = host.size() >= 2 && host.front() == '[' && host.back() == ']';
  if (host.empty() || (!bracketed && host.find(':') != std::string_view::npos)) {
    reject(uri, "expected tcp://<host>:<port> (an IPv6 host goes in brackets: tcp://[::1]:5555)");
  }
  int port = 0;
  const auto [end, error] = std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
  if (port_text.empty() || error != std::errc() || end != port_text.data() + port_text.size() || port < 1 ||
      port > 65535) {
    reject(uri, "the port must be an integer in 1..65535, got '" + std::string(port_text) + "'");
  }
  endpoint.address = std::string(host);
  endpoint.port = port;
  return endpoint;
}

bool is_local(const Endpoint& endpoint) {
  if (endpoint.transport != EndpointTransport::tcp) return true;  // Unix socket or in-process
  std::string host = endpoint.address;
  if (host == "localhost") return true;
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']') {
    in6_addr v6{};
    if (::inet_pton(AF_INET6, host.substr(1, host.size() - 2).c_str(), &v6) != 1) return false;
    if (IN6_IS_ADDR_LOOPBACK(&v6)) return true;
    return IN6_IS_ADDR_V4MAPPED(&v6) && v6.s6_addr[12] == 127;  // ::ffff:127.x.y.z
  }
  in_addr v4{};
  if (::inet_pton(AF_INET, host.c_str(), &v4) != 1) return false;  // a host or interface name: not provably local
  return (ntohl(v4.s_addr) >> 24) == 127;
}

}  // namespace cosim::scenario
