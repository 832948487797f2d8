// A DEM that breaks the protocol on purpose, for the coupler's side of message rejection. It speaks cosim.proto
// correctly (free fall under gravity, symplectic Euler, no contacts) until step 3, then answers that StepRequest
// with the bad reply named by the environment variable COSIM_BAD_DEM:
//   garbage  bytes that are not an Envelope        version  a StepReply of protocol version 99
//   nan      a NaN velocity                         count    states of one particle too few
//   step     the reply of another step              time     a time that is not the request's
//   bad_dem serve ENDPOINT [ignored options]
#include "cosim/geometry/polygon.hpp"
#include "cosim/scenario/loader.hpp"
#include "cosim.pb.h"
#include "cosim/wire/codec.hpp"

#include <Eigen/Geometry>
#include <zmq.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

using namespace cosim;

namespace {

constexpr std::uint64_t kBadStep = 3;

std::string bad_reply(const std::string& mode, wire::StepReply reply) {
  if (mode == "garbage") return "\xff\xfe this is not a cosim envelope";
  if (mode == "nan") reply.states[0].velocity.y() = std::numeric_limits<double>::quiet_NaN();
  if (mode == "count") reply.states.pop_back();
  if (mode == "step") reply.step += 1;
  if (mode == "time") reply.time += 1.0;
  std::string bytes = wire::encode(reply);
  if (mode == "version") {
    wire::v1::Envelope env;
    env.ParseFromString(bytes);
    env.set_protocol_version(99);
    bytes = env.SerializeAsString();
  }
  return bytes;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || std::string(argv[1]) != "serve") {
    std::fprintf(stderr, "usage: %s serve ENDPOINT\n", argv[0]);
    return 2;
  }
  const char* mode_env = std::getenv("COSIM_BAD_DEM");
  const std::string mode = mode_env ? mode_env : "";
  zmq::context_t context;
  zmq::socket_t socket(context, zmq::socket_type::dealer);
  socket.set(zmq::sockopt::linger, 1000);
  socket.bind(argv[2]);
  auto receive = [&] {
    zmq::message_t frame;
    (void)socket.recv(frame);
    return wire::decode(frame.to_string_view(), "coupler");
  };
  auto send = [&](const std::string& bytes) { socket.send(zmq::buffer(bytes), zmq::send_flags::none); };

  const auto hello = std::get<wire::Hello>(receive());
  const auto s = scenario::parse_scenario(hello.scenario_yaml, hello.scenario_name);
  wire::Setup setup;
  setup.box = {s.box.width, s.box.height, s.box.lid};
  setup.dt = *s.time.dt;
  setup.end_time = s.time.end;
  std::uint32_t id = 0;
  for (const auto& p : std::get<scenario::ParticleList>(s.particles)) {
    const Eigen::Vector2d c = geometry::centroid(p.vertices);
    wire::ParticleShape shape{id, {}, s.material.density * geometry::area(p.vertices),
                              s.material.density * geometry::second_moment_about(p.vertices, c)};
    for (const auto& v : p.vertices) shape.outline.push_back(v - c);
    setup.particles.push_back(shape);
    setup.initial.push_back({id, p.position + Eigen::Rotation2Dd(p.angle) * c, p.angle, p.velocity, p.angular_velocity});
    ++id;
  }
  wire::Handshake handshake{"bad-dem", "test", wire::SolverKind::dem, {}};
  handshake.capabilities.provides_poses = true;
  send(wire::encode(handshake));
  send(wire::encode(setup));

  auto states = setup.initial;
  for (;;) {
    const auto message = receive();
    if (std::holds_alternative<wire::Shutdown>(message)) {
      send(wire::encode(wire::Shutdown{"acknowledged"}));
      return 0;
    }
    const auto& request = std::get<wire::StepRequest>(message);
    for (auto& state : states) {
      state.velocity += request.dt * s.gravity;
      state.position += request.dt * state.velocity;
    }
    wire::StepReply reply;
    reply.step = request.step;
    reply.time = request.time + request.dt;
    reply.states = states;
    send(request.step == kBadStep ? bad_reply(mode, reply) : wire::encode(reply));
  }
}
