// ZeroMQ transport: one DEALER socket per peer, poll-based receive timeouts, a size limit, decode on receive,
// the endpoint policy and CURVE (channel.hpp).
#include "cosim/wire/channel.hpp"

#include "cosim/scenario/endpoint.hpp"
#include "zap_handler.hpp"

#include <zmq.hpp>

#include <cstring>
#include <sstream>

namespace cosim::wire {

namespace {

constexpr const char* kMonitorEndpoint = "inproc://cosim.wire.monitor";  // per context, so one per channel
constexpr int kHandshakeFailures =
    ZMQ_EVENT_HANDSHAKE_FAILED_NO_DETAIL | ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL | ZMQ_EVENT_HANDSHAKE_FAILED_AUTH;

std::string ms(std::chrono::milliseconds t) {
  std::ostringstream out;
  out << static_cast<double>(t.count()) / 1000.0 << " s";
  return out.str();
}

std::string hex(std::uint32_t value) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%08x", value);
  return text;
}

}  // namespace

bool is_local_endpoint(const std::string& endpoint) {
  const auto separator = endpoint.find("://");
  if (separator == std::string::npos) return false;
  const std::string scheme = endpoint.substr(0, separator);
  if (scheme == "ipc" || scheme == "inproc") return true;
  if (scheme != "tcp") return false;
  const std::string rest = endpoint.substr(separator + 3);
  const auto colon = rest.rfind(':');
  if (colon == std::string::npos) return false;
  scenario::Endpoint parsed;
  parsed.transport = scenario::EndpointTransport::tcp;
  parsed.address = rest.substr(0, colon);
  return scenario::is_local(parsed);
}

struct Channel::Impl {
  Impl(std::string peer_name, ChannelOptions channel_options)
      : peer(std::move(peer_name)), options(std::move(channel_options)) {
    // A message over the limit makes ZeroMQ drop it and the connection: the receiver then times out.
    socket.set(zmq::sockopt::maxmsgsize, static_cast<int64_t>(options.max_message_bytes));
    socket.set(zmq::sockopt::sndtimeo, static_cast<int>(options.send_timeout.count()));
    socket.set(zmq::sockopt::linger, 1000);  // ms: the last message (a Shutdown) still leaves on close
  }

  /// Refuses a non-local endpoint without CURVE; applies the CURVE options for the given side.
  void secure(const std::string& endpoint, bool server) {
    if (!options.curve) {
      if (!is_local_endpoint(endpoint))
        throw InsecureEndpoint("wire: refusing to " + std::string(server ? "bind" : "connect to") + " '" + endpoint +
                               "' (" + peer + ") without CURVE keys: it is reachable from the network; only ipc://"
                               " and tcp on 127.0.0.0/8, [::1] or localhost go in the clear. Give " +
                               options.curve_setting + " to allow it");
      return;
    }
    require_curve();
    const auto& curve = *options.curve;
    check_z85_key(curve.own.public_key, "this side's public key");
    check_z85_key(curve.own.secret_key, "this side's secret key");
    if (server) {
      zap = std::make_unique<ZapHandler>(context, curve.allowed_clients, "the channel bound at " + endpoint);
      socket.set(zmq::sockopt::zap_domain, "cosim");
      socket.set(zmq::sockopt::curve_server, true);
      socket.set(zmq::sockopt::curve_secretkey, curve.own.secret_key);
    } else {
      check_z85_key(curve.server_public_key, "the server's public key");
      socket.set(zmq::sockopt::curve_serverkey, curve.server_public_key);
      socket.set(zmq::sockopt::curve_publickey, curve.own.public_key);
      socket.set(zmq::sockopt::curve_secretkey, curve.own.secret_key);
    }
  }

  /// Connecting side: watch the socket's handshakes, so a refused key is an error at once.
  void watch_handshakes() {
    if (::zmq_socket_monitor(socket.handle(), kMonitorEndpoint, kHandshakeFailures) != 0)
      throw WireError("wire: cannot monitor the socket to '" + peer + "': " + ::zmq_strerror(::zmq_errno()));
    monitor = zmq::socket_t(context, zmq::socket_type::pair);
    monitor.set(zmq::sockopt::linger, 0);
    monitor.connect(kMonitorEndpoint);
  }

  /// Reads one monitor event and throws AuthenticationFailed describing it.
  [[noreturn]] void handshake_failed() {
    zmq::message_t event, address;
    std::uint16_t id = 0;
    std::uint32_t value = 0;
    if (monitor.recv(event, zmq::recv_flags::dontwait) && event.size() >= 6) {
      std::memcpy(&id, event.data(), sizeof id);
      std::memcpy(&value, static_cast<const char*>(event.data()) + 2, sizeof value);
      if (event.more()) (void)monitor.recv(address, zmq::recv_flags::dontwait);
    }
    std::string what = "wire: the security handshake with '" + peer + "' at " + endpoint + " failed: ";
    if (id == ZMQ_EVENT_HANDSHAKE_FAILED_AUTH)
      what += "it refused this side's CURVE public key " + options.curve->own.public_key + " (ZAP status " +
              std::to_string(value) + "): the key is not in its allow-list";
    else {
      // The server ends a handshake it cannot accept by closing the connection: a server key that is not the
      // server's (it cannot decrypt our HELLO) and a mechanism mismatch look the same from this side.
      const std::string how = id == ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL ? "protocol error " + hex(value)
                                                                        : std::strerror(static_cast<int>(value));
      what += "it closed the connection during the handshake (" + how + "): ";
      what += options.curve ? "the server public key " + options.curve->server_public_key +
                                  " given here is probably not the key of that server, or it does not use CURVE"
                            : "it may require CURVE keys; give " + options.curve_setting;
    }
    throw AuthenticationFailed(what);
  }

  zmq::context_t context{1};
  std::unique_ptr<ZapHandler> zap;  // the bound side under CURVE; outlives the socket it authenticates for
  zmq::socket_t socket{context, zmq::socket_type::dealer};
  zmq::socket_t monitor;  // the connecting side: handshake failures of `socket`
  std::string peer;
  std::string endpoint;
  ChannelOptions options;
};

Channel::Channel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Channel::Channel(Channel&&) noexcept = default;
Channel& Channel::operator=(Channel&&) noexcept = default;
Channel::~Channel() = default;

Channel Channel::bind(const std::string& endpoint, std::string peer, ChannelOptions options) {
  auto impl = std::make_unique<Impl>(std::move(peer), std::move(options));
  impl->secure(endpoint, /*server=*/true);
  try {
    impl->socket.bind(endpoint);
  } catch (const zmq::error_t& e) {
    throw WireError("wire: cannot bind '" + endpoint + "' for " + impl->peer + ": " + e.what());
  }
  impl->endpoint = impl->socket.get(zmq::sockopt::last_endpoint);
  return Channel(std::move(impl));
}

Channel Channel::connect(const std::string& endpoint, std::string peer, ChannelOptions options) {
  auto impl = std::make_unique<Impl>(std::move(peer), std::move(options));
  impl->secure(endpoint, /*server=*/false);
  impl->endpoint = endpoint;
  impl->watch_handshakes();
  try {
    impl->socket.connect(endpoint);
  } catch (const zmq::error_t& e) {
    throw WireError("wire: cannot connect to '" + endpoint + "' (" + impl->peer + "): " + e.what());
  }
  return Channel(std::move(impl));
}

void Channel::send(const Message& message) {
  const std::string bytes = encode(message);
  const auto timed_out = [&] {
    return PeerTimeout("wire: '" + impl_->peer + "' at " + impl_->endpoint + " did not take " +
                       std::string(message_name(message)) + " within " + ms(impl_->options.send_timeout));
  };
  if (impl_->monitor) {
    // The connecting side. A handshake that failed on this side as a protocol error (e.g. the server's greeting names
    // another mechanism) ends the session for good, with no reconnect, so no peer would ever take the message: wait
    // until the socket can take it or the monitor reports the failure, whichever comes first.
    const auto deadline = std::chrono::steady_clock::now() + impl_->options.send_timeout;
    zmq::pollitem_t items[2] = {{impl_->socket.handle(), 0, ZMQ_POLLOUT, 0}, {impl_->monitor.handle(), 0, ZMQ_POLLIN, 0}};
    for (;;) {
      const auto now = std::chrono::steady_clock::now();
      if (now >= deadline) throw timed_out();
      if (zmq::poll(items, 2, std::chrono::ceil<std::chrono::milliseconds>(deadline - now)) > 0) {
        if (items[1].revents & ZMQ_POLLIN) impl_->handshake_failed();
        if (items[0].revents & ZMQ_POLLOUT) break;
      }
    }
  }
  zmq::send_result_t sent;
  try {
    sent = impl_->socket.send(zmq::buffer(bytes), zmq::send_flags::none);
  } catch (const zmq::error_t& e) {
    throw WireError("wire: sending " + std::string(message_name(message)) + " to '" + impl_->peer + "' at " +
                    impl_->endpoint + " failed: " + e.what());
  }
  if (!sent) throw timed_out();
}

Message Channel::receive() {
  const auto& o = impl_->options;
  const auto deadline = std::chrono::steady_clock::now() + o.receive_timeout;
  const bool watching = static_cast<bool>(impl_->monitor);
  zmq::pollitem_t items[2] = {{impl_->socket.handle(), 0, ZMQ_POLLIN, 0},
                              {watching ? impl_->monitor.handle() : nullptr, 0, ZMQ_POLLIN, 0}};
  for (;;) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline)
      throw PeerTimeout("wire: no message from '" + impl_->peer + "' at " + impl_->endpoint + " within " +
                        ms(o.receive_timeout));
    const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - now);
    const auto slice = o.while_waiting ? std::min(left, o.poll_interval) : left;
    if (zmq::poll(items, watching ? 2 : 1, slice) > 0) {
      if (items[0].revents & ZMQ_POLLIN) break;
      if (watching && (items[1].revents & ZMQ_POLLIN)) impl_->handshake_failed();
    }
    if (o.while_waiting) o.while_waiting();
  }
  zmq::message_t frame;
  if (!impl_->socket.recv(frame, zmq::recv_flags::dontwait))
    throw WireError("wire: '" + impl_->peer + "': poll reported a message that could not be received");
  return decode(frame.to_string_view(), impl_->peer, o.max_message_bytes);
}

void Channel::unexpected(const Message& got, std::string_view expected) const {
  if (const auto* error = std::get_if<ErrorReport>(&got)) {
    std::string what = "'" + impl_->peer + "' failed";
    if (error->has_step) what += " in step " + std::to_string(error->step);
    throw PeerFailed(what + ": " + error->message);
  }
  throw WireError("wire: message from '" + impl_->peer + "': expected " + std::string(expected) + ", got " +
                  std::string(message_name(got)));
}

const std::string& Channel::peer() const { return impl_->peer; }
const std::string& Channel::endpoint() const { return impl_->endpoint; }
const ChannelOptions& Channel::options() const { return impl_->options; }
void Channel::set_receive_timeout(std::chrono::milliseconds timeout) { impl_->options.receive_timeout = timeout; }

}  // namespace cosim::wire
