#include "raw_coupler.hpp"

#include "cosim/wire/codec.hpp"

#include <fstream>
#include <sstream>

namespace cosim::security::testing {

std::filesystem::path binary(const std::string& name) { return std::filesystem::path(COSIM_BINARY_DIR) / "bin" / name; }

namespace {

std::vector<std::string> serve_arguments(const std::string& endpoint, const std::vector<std::string>& extra) {
  std::vector<std::string> args = {"serve", endpoint, "--idle-timeout", "60"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

}  // namespace

RawCoupler::RawCoupler(const std::string& program, const std::filesystem::path& folder,
                       const std::vector<std::string>& extra)
    : program_(program),
      stderr_file_(folder / (program + ".stderr")),
      process_(coupler::SolverProcess::spawn(binary(program),
                                             serve_arguments("ipc://" + (folder / (program + ".ipc")).string(), extra),
                                             program, {folder / (program + ".stdout"), stderr_file_})),
      socket_(context_, zmq::socket_type::dealer) {
  socket_.set(zmq::sockopt::linger, 0);
  socket_.connect("ipc://" + (folder / (program + ".ipc")).string());  // queues until the solver binds
}

RawCoupler::~RawCoupler() { process_.terminate(std::chrono::milliseconds(500)); }

void RawCoupler::send_bytes(const std::string& bytes) { socket_.send(zmq::buffer(bytes), zmq::send_flags::none); }

void RawCoupler::send(const wire::Message& message) { send_bytes(wire::encode(message)); }

std::optional<wire::Message> RawCoupler::receive(std::chrono::milliseconds timeout) {
  zmq::pollitem_t item{socket_.handle(), 0, ZMQ_POLLIN, 0};
  if (zmq::poll(&item, 1, timeout) == 0) return std::nullopt;
  zmq::message_t frame;
  (void)socket_.recv(frame, zmq::recv_flags::dontwait);
  return wire::decode(frame.to_string_view(), program_);
}

coupler::ExitStatus RawCoupler::wait(std::chrono::milliseconds timeout) {
  if (auto status = process_.wait_for(timeout)) return *status;
  return process_.terminate();
}

std::string RawCoupler::stderr_text() const {
  std::ifstream in(stderr_file_);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace cosim::security::testing
