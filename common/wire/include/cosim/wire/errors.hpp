// Errors of the wire layer. Every message names the peer and, where there is one, the message type.
#pragma once

#include <stdexcept>
#include <string>

namespace cosim::wire {

/// A message could not be sent, received, decoded or failed validation.
class WireError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The peer sent nothing within the receive timeout (or did not take a message within the send timeout).
class PeerTimeout : public WireError {
 public:
  using WireError::WireError;
};

/// The peer sent an ErrorReport: it cannot continue. what() carries the peer's name and its message.
class PeerFailed : public WireError {
 public:
  using WireError::WireError;
};

/// The security handshake with the peer failed: it refused this side's CURVE key (not in its allow-list), or the
/// peer could not prove the server key given here, or the two sides use different mechanisms (one without CURVE).
class AuthenticationFailed : public WireError {
 public:
  using WireError::WireError;
};

/// Refused before any socket exists: a tcp endpoint reachable from the network without CURVE keys.
class InsecureEndpoint : public WireError {
 public:
  using WireError::WireError;
};

}  // namespace cosim::wire
