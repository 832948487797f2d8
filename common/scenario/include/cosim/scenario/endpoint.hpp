#pragma once
// ZeroMQ endpoint strings, checked before anything connects.

#include <string_view>

#include "cosim/scenario/scenario.hpp"

namespace cosim::scenario {

/// Parses "ipc://<path>", "tcp://<host>:<port>" (port 1..65535; host may be a name, an address, "*" or a
/// bracketed IPv6 address) or "inproc://<name>". An ipc path may have at most 107 characters (a Unix socket).
/// @throws std::invalid_argument whose what() says what is wrong and what was expected.
Endpoint parse_endpoint(std::string_view uri);

/// Whether `endpoint` can only be reached from this host: ipc:// and inproc://, and tcp:// on a loopback
/// address (127.0.0.0/8, ::1 and its IPv4-mapped form, or the name "localhost"). Everything else — "*",
/// 0.0.0.0, [::], any other address, host or interface name — is reachable from the network, and the wire
/// refuses it without CURVE keys (docs/reliability.md, "Security").
bool is_local(const Endpoint& endpoint);

}  // namespace cosim::scenario
