// ZeroMQ transport: one DEALER socket per peer, poll-based receive timeouts, a size limit, decode on receive.
#include "cosim/wire/channel.hpp"

#include <zmq.hpp>

#include <sstream>

namespace cosim::wire {

struct Channel::Impl {
  Impl(std::string peer_name, ChannelOptions channel_options)
      : peer(std::move(peer_name)), options(std::move(channel_options)) {
    // A message over the limit makes ZeroMQ drop it and the connection: the receiver then times out.
    socket.set(zmq::sockopt::maxmsgsize, static_cast<int64_t>(options.max_message_bytes));
    socket.set(zmq::sockopt::sndtimeo, static_cast<int>(options.send_timeout.count()));
    socket.set(zmq::sockopt::linger, 1000);  // ms: the last message (a Shutdown) still leaves on close
  }
  zmq::context_t context{1};
  zmq::socket_t socket{context, zmq::socket_type::dealer};
  std::string peer;
  std::string endpoint;
  ChannelOptions options;
};

namespace {

std::string ms(std::chrono::milliseconds t) {
  std::ostringstream out;
  out << static_cast<double>(t.count()) / 1000.0 << " s";
  return out.str();
}

}  // namespace

Channel::Channel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Channel::Channel(Channel&&) noexcept = default;
Channel& Channel::operator=(Channel&&) noexcept = default;
Channel::~Channel() = default;

Channel Channel::bind(const std::string& endpoint, std::string peer, ChannelOptions options) {
  auto impl = std::make_unique<Impl>(std::move(peer), std::move(options));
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
  try {
    impl->socket.connect(endpoint);
  } catch (const zmq::error_t& e) {
    throw WireError("wire: cannot connect to '" + endpoint + "' (" + impl->peer + "): " + e.what());
  }
  impl->endpoint = endpoint;
  return Channel(std::move(impl));
}

void Channel::send(const Message& message) {
  const std::string bytes = encode(message);
  zmq::send_result_t sent;
  try {
    sent = impl_->socket.send(zmq::buffer(bytes), zmq::send_flags::none);
  } catch (const zmq::error_t& e) {
    throw WireError("wire: sending " + std::string(message_name(message)) + " to '" + impl_->peer + "' at " +
                    impl_->endpoint + " failed: " + e.what());
  }
  if (!sent)
    throw PeerTimeout("wire: '" + impl_->peer + "' at " + impl_->endpoint + " did not take " +
                      std::string(message_name(message)) + " within " + ms(impl_->options.send_timeout));
}

Message Channel::receive() {
  const auto& o = impl_->options;
  const auto deadline = std::chrono::steady_clock::now() + o.receive_timeout;
  zmq::pollitem_t item{impl_->socket.handle(), 0, ZMQ_POLLIN, 0};
  for (;;) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline)
      throw PeerTimeout("wire: no message from '" + impl_->peer + "' at " + impl_->endpoint + " within " +
                        ms(o.receive_timeout));
    const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - now);
    const auto slice = o.while_waiting ? std::min(left, o.poll_interval) : left;
    if (zmq::poll(&item, 1, slice) > 0) break;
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
