// A ZAP handler (ZeroMQ Authentication Protocol, ZMTP RFC 27) that admits CURVE clients by public key.
// Private to cosim::wire: a Channel that binds under CURVE owns one, in the Channel's own ZeroMQ context.
//
// libzmq asks the handler bound at inproc://zeromq.zap.01 of the socket's context about every client after the
// CURVE handshake has proven the client holds the secret key of the public key it presents. Without a handler a
// CURVE server admits every client, so the handler is bound *before* the server socket binds its endpoint.
// Request frames: version "1.0", request id, domain, address, routing id, mechanism, credentials (for CURVE one
// frame: the client's 32-byte public key). Reply: version, request id, status code ("200" admitted, "400"
// refused), status text, user id, metadata (empty).
#pragma once

#include <zmq.hpp>

#include <atomic>
#include <cstddef>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace cosim::wire {

class ZapHandler {
 public:
  /// Binds inproc://zeromq.zap.01 in `context` and answers requests on a thread until destroyed.
  /// `allowed_clients`: Z85 public keys; `server_name` names the bound channel in the refusal lines on stderr.
  ZapHandler(zmq::context_t& context, const std::vector<std::string>& allowed_clients, std::string server_name);
  ~ZapHandler();
  ZapHandler(const ZapHandler&) = delete;
  ZapHandler& operator=(const ZapHandler&) = delete;

  /// How many clients were refused so far.
  std::size_t refused() const { return refused_.load(); }

 private:
  void run();
  void answer(std::vector<zmq::message_t>& request);

  zmq::socket_t socket_;  // REP: ZAP is one request, one reply
  std::set<std::string> allowed_;  // 32-byte binary keys, as libzmq hands them over
  std::string server_name_;
  std::atomic<bool> stop_{false};
  std::atomic<std::size_t> refused_{0};
  std::thread thread_;
};

}  // namespace cosim::wire
