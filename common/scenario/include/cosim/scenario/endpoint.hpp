#pragma once
// ZeroMQ endpoint strings, checked before anything connects.

#include <string_view>

#include "cosim/scenario/scenario.hpp"

namespace cosim::scenario {

/// Parses "ipc://<path>", "tcp://<host>:<port>" (port 1..65535; host may be a name, an address, "*" or a
/// bracketed IPv6 address) or "inproc://<name>". An ipc path may have at most 107 characters (a Unix socket).
/// @throws std::invalid_argument whose what() says what is wrong and what was expected.
Endpoint parse_endpoint(std::string_view uri);

}  // namespace cosim::scenario
