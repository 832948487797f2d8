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

}  // namespace cosim::wire
