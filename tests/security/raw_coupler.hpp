// The test plays the coupler: a real solver executable (`dem serve`, `fluid serve`) started with an argument
// vector, and a raw ZeroMQ DEALER socket to it, so the test can send any bytes — also those no Channel would
// send — and read what the solver answers.
#pragma once

#include "cosim/coupler/solver_process.hpp"
#include "cosim/wire/messages.hpp"

#include <zmq.hpp>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cosim::security::testing {

/// build/bin/<name>
std::filesystem::path binary(const std::string& name);

class RawCoupler {
 public:
  /// Starts `program serve ipc://<folder>/<program>.ipc <extra...>` with stderr in <folder>/<program>.stderr.
  RawCoupler(const std::string& program, const std::filesystem::path& folder,
             const std::vector<std::string>& extra = {});
  ~RawCoupler();

  void send_bytes(const std::string& bytes);
  void send(const wire::Message& message);
  /// The next message, decoded and validated (peer name: the program); nullopt after `timeout`.
  std::optional<wire::Message> receive(std::chrono::milliseconds timeout = std::chrono::seconds(20));
  /// receive(), requiring a T (fails the test otherwise).
  template <class T>
  T receive_as(std::chrono::milliseconds timeout = std::chrono::seconds(20)) {
    auto m = receive(timeout);
    if (!m) throw std::runtime_error(program_ + ": no answer within the timeout");
    if (auto* t = std::get_if<T>(&*m)) return std::move(*t);
    if (auto* e = std::get_if<wire::ErrorReport>(&*m)) throw std::runtime_error(program_ + " reported: " + e->message);
    throw std::runtime_error(program_ + ": unexpected " + std::string(wire::message_name(*m)));
  }
  /// Waits for the solver to end (terminates it after `timeout`).
  coupler::ExitStatus wait(std::chrono::milliseconds timeout = std::chrono::seconds(10));
  std::string stderr_text() const;

 private:
  std::string program_;
  std::filesystem::path stderr_file_;
  coupler::SolverProcess process_;
  zmq::context_t context_;
  zmq::socket_t socket_;
};

}  // namespace cosim::security::testing
