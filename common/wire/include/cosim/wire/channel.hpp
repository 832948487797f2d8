// A message channel to one peer over ZeroMQ. DEALER sockets on both sides (no REQ/REP state machine to wedge
// after a lost reply); the solver binds its endpoint, the coupler connects. Every receive has a timeout, so a
// silent or dead peer becomes a PeerTimeout naming the peer; every received message is decoded and validated
// (codec.hpp). Endpoints: ipc://path or tcp://host:port (tcp://127.0.0.1:* binds a free port).
//
// Security (docs/reliability.md, "Security"): without CURVE keys a channel binds or connects only endpoints
// reachable from this host alone (ipc://, inproc://, tcp on 127.0.0.0/8, [::1], localhost); anything else is
// refused up front (InsecureEndpoint). With ChannelOptions::curve the bound side is the CURVE server and admits
// only the clients of its allow-list (a ZAP handler in the channel's own context); the connecting side must know
// the server's public key. A failed handshake is reported at once by the connecting side (AuthenticationFailed,
// naming the peer), not after the receive timeout.
#pragma once

#include "cosim/wire/codec.hpp"
#include "cosim/wire/curve.hpp"
#include "cosim/wire/errors.hpp"
#include "cosim/wire/messages.hpp"

#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace cosim::wire {

struct ChannelOptions {
  std::chrono::milliseconds receive_timeout{30000};  ///< longest silence accepted from the peer
  std::chrono::milliseconds send_timeout{30000};     ///< longest wait for the peer to take a message
  std::size_t max_message_bytes = kDefaultMaxMessageBytes;  ///< larger messages are dropped by ZeroMQ
  /// Called about every `poll_interval` while waiting for a message; may throw to abandon the wait (the
  /// coupler uses it to notice a child process that exited, or Ctrl-C).
  std::function<void()> while_waiting;
  std::chrono::milliseconds poll_interval{50};
  /// CURVE keys (curve.hpp); absent: plain ZMTP, allowed on local endpoints only (see above).
  std::optional<CurveOptions> curve;
  /// The setting that gives this channel CURVE keys, named when a non-local endpoint is refused without them
  /// (e.g. "coupling.curve.keys", "--curve-secret and --curve-allow").
  std::string curve_setting = "CURVE keys (ChannelOptions::curve)";
};

/// Whether a ZeroMQ endpoint string is reachable from this host only (scenario::is_local; a tcp port may be
/// "*"). Anything the wire cannot classify counts as not local.
bool is_local_endpoint(const std::string& endpoint);

class Channel {
 public:
  /// Binds `endpoint` (solver side). `peer` is the name used in errors ("coupler").
  /// @throws InsecureEndpoint (a non-local endpoint without curve), WireError (CURVE unavailable, bind failed).
  static Channel bind(const std::string& endpoint, std::string peer, ChannelOptions options = {});
  /// Connects to `endpoint` (coupler side). The peer may start later: messages queue until it binds.
  /// @throws InsecureEndpoint, WireError as bind().
  static Channel connect(const std::string& endpoint, std::string peer, ChannelOptions options = {});

  Channel(Channel&&) noexcept;
  Channel& operator=(Channel&&) noexcept;
  Channel(const Channel&) = delete;
  Channel& operator=(const Channel&) = delete;
  ~Channel();

  /// @throws PeerTimeout if the peer does not take the message within send_timeout.
  void send(const Message& message);

  /// Waits up to receive_timeout for one message and decodes it.
  /// @throws PeerTimeout naming the peer; AuthenticationFailed (connecting side) when the security handshake
  ///         failed; WireError if the message is invalid.
  Message receive();

  /// receive(), then requires type T. An ErrorReport from the peer throws PeerFailed with its message;
  /// any other type throws WireError naming what was expected and what came.
  template <class T>
  T receive_as() {
    Message m = receive();
    if (auto* t = std::get_if<T>(&m)) return std::move(*t);
    unexpected(m, message_name(Message{T{}}));
  }

  const std::string& peer() const;
  /// The endpoint actually bound or connected (a tcp port chosen by the system is filled in).
  const std::string& endpoint() const;
  const ChannelOptions& options() const;
  void set_receive_timeout(std::chrono::milliseconds timeout);

 private:
  struct Impl;
  explicit Channel(std::unique_ptr<Impl> impl);
  [[noreturn]] void unexpected(const Message& got, std::string_view expected) const;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cosim::wire
