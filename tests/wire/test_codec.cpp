// Round trip of every message through encode/decode, and rejection of every kind of invalid input.
#include "cosim/wire/codec.hpp"
#include "cosim/wire/errors.hpp"
#include "cosim.pb.h"
#include "sample_messages.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace cosim::wire {
namespace {

using testing::every_message;

/// Runs `f` and returns the WireError message it throws (fails the test if it does not throw).
template <class F>
std::string wire_error_of(F&& f) {
  try {
    f();
  } catch (const WireError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no WireError thrown";
  return {};
}

TEST(WireCodec, EveryMessageRoundTripsExactly) {
  const auto messages = every_message();
  ASSERT_EQ(messages.size(), std::variant_size_v<Message>);
  for (const auto& m : messages) {
    const Message back = decode(encode(m), "peer");
    EXPECT_EQ(back.index(), m.index()) << message_name(m);
    EXPECT_TRUE(back == m) << message_name(m) << " changed in the round trip";
  }
}

TEST(WireCodec, RejectsAnotherProtocolVersion) {
  std::string bytes = encode(Shutdown{"x"});
  // Field 1 (protocol_version, varint) is serialized first: tag 0x08, then the value.
  ASSERT_EQ(bytes[0], '\x08');
  ASSERT_EQ(bytes[1], static_cast<char>(kProtocolVersion));
  bytes[1] = static_cast<char>(kProtocolVersion + 1);
  const auto what = wire_error_of([&] { decode(bytes, "fluid"); });
  EXPECT_NE(what.find("'fluid'"), std::string::npos) << what;
  EXPECT_NE(what.find("protocol version 2"), std::string::npos) << what;
}

TEST(WireCodec, RejectsGarbageBytesNamingThePeer) {
  const std::string garbage = "\xff\xff\xff\xff this is not protobuf";
  const auto what = wire_error_of([&] { decode(garbage, "dem"); });
  EXPECT_NE(what.find("'dem'"), std::string::npos) << what;
  EXPECT_NE(what.find("not a cosim.wire.v1.Envelope"), std::string::npos) << what;
}

TEST(WireCodec, RejectsAnEnvelopeWithoutBody) {
  v1::Envelope env;
  env.set_protocol_version(kProtocolVersion);
  const auto what = wire_error_of([&] { decode(env.SerializeAsString(), "dem"); });
  EXPECT_NE(what.find("no body"), std::string::npos) << what;
}

TEST(WireCodec, RejectsOversizeMessages) {
  const std::string bytes = encode(testing::sample_step_reply(100));
  EXPECT_NO_THROW(decode(bytes, "dem", bytes.size()));
  const auto what = wire_error_of([&] { decode(bytes, "dem", bytes.size() - 1); });
  EXPECT_NE(what.find("exceeds the limit"), std::string::npos) << what;
}

TEST(WireCodec, RejectsNonFiniteNumbersNamingTheField) {
  auto reply = testing::sample_step_reply(3);
  reply.states[2].velocity.y() = std::numeric_limits<double>::quiet_NaN();
  auto what = wire_error_of([&] { decode(encode(reply), "dem"); });
  EXPECT_NE(what.find("(StepReply): states.vy[2] is not finite"), std::string::npos) << what;

  reply = testing::sample_step_reply(3);
  reply.fluid_energy->dissipation_rate = std::numeric_limits<double>::infinity();
  what = wire_error_of([&] { decode(encode(reply), "fluid"); });
  EXPECT_NE(what.find("fluid_energy.dissipation_rate is not finite"), std::string::npos) << what;
  reply = testing::sample_step_reply(3);
  reply.dem_energy->sliding = std::numeric_limits<double>::quiet_NaN();
  what = wire_error_of([&] { decode(encode(reply), "dem"); });
  EXPECT_NE(what.find("dem_energy.sliding is not finite"), std::string::npos) << what;

  auto request = testing::sample_step_request(3);
  request.loads[1].torque = std::numeric_limits<double>::infinity();
  what = wire_error_of([&] { decode(encode(request), "coupler"); });
  EXPECT_NE(what.find("loads.torque[1] is not finite"), std::string::npos) << what;

  request = testing::sample_step_request(3);
  request.time = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(decode(encode(request), "coupler"), WireError);
}

TEST(WireCodec, RejectsPerParticleArraysOfDifferentLengths) {
  v1::Envelope env;
  env.ParseFromString(encode(testing::sample_step_reply(4)));
  env.mutable_step_reply()->mutable_states()->mutable_omega()->RemoveLast();
  auto what = wire_error_of([&] { decode(env.SerializeAsString(), "dem"); });
  EXPECT_NE(what.find("states.omega has 3 entries, expected 4"), std::string::npos) << what;

  env.ParseFromString(encode(testing::sample_step_reply(4)));
  env.mutable_step_reply()->mutable_loads()->mutable_viscous()->mutable_fx()->RemoveLast();
  EXPECT_THROW(decode(env.SerializeAsString(), "fluid"), WireError);

  env.ParseFromString(encode(testing::sample_step_reply(4)));
  env.mutable_step_reply()->mutable_loads()->mutable_viscous()->Clear();
  what = wire_error_of([&] { decode(env.SerializeAsString(), "fluid"); });
  EXPECT_NE(what.find("loads.viscous has 0 entries, expected 4"), std::string::npos) << what;

  env.ParseFromString(encode(testing::sample_step_reply(4)));
  env.mutable_step_reply()->mutable_loads()->mutable_reaction()->mutable_torque()->RemoveLast();
  what = wire_error_of([&] { decode(env.SerializeAsString(), "fluid"); });
  EXPECT_NE(what.find("loads.reaction.torque has 3 entries, expected 4"), std::string::npos) << what;

  env.ParseFromString(encode(testing::sample_step_reply(4)));
  env.mutable_step_reply()->mutable_loads()->mutable_reaction()->Clear();  // no reaction: allowed (the drag law)
  const auto decoded = std::get<StepReply>(decode(env.SerializeAsString(), "fluid"));
  EXPECT_FALSE(decoded.loads[2].reaction.has_value());
  EXPECT_EQ(decoded.loads[2].total(), decoded.loads[2].pressure + decoded.loads[2].viscous);
}

TEST(WireCodec, RejectsInconsistentSetups) {
  v1::Envelope env;
  env.ParseFromString(encode(testing::sample_setup(3)));
  env.mutable_setup()->mutable_offsets()->Set(3, 100);
  auto what = wire_error_of([&] { decode(env.SerializeAsString(), "dem"); });
  EXPECT_NE(what.find("does not match the"), std::string::npos) << what;

  auto setup = testing::sample_setup(3);
  setup.particles[1].outline.resize(2);
  what = wire_error_of([&] { decode(encode(setup), "dem"); });
  EXPECT_NE(what.find("particle 11: outline has 2 vertices"), std::string::npos) << what;

  setup = testing::sample_setup(3);
  setup.particles[0].mass = 0.0;
  what = wire_error_of([&] { decode(encode(setup), "dem"); });
  EXPECT_NE(what.find("mass[0] must be > 0"), std::string::npos) << what;

  setup = testing::sample_setup(3);
  setup.initial.pop_back();
  what = wire_error_of([&] { decode(encode(setup), "dem"); });
  EXPECT_NE(what.find("initial.ids has 2 entries, expected 3"), std::string::npos) << what;

  setup = testing::sample_setup(3);
  setup.initial[1].id = 99;
  EXPECT_THROW(decode(encode(setup), "dem"), WireError);

  setup = testing::sample_setup(3);
  setup.dt = -1e-5;
  EXPECT_THROW(decode(encode(setup), "dem"), WireError);
}

TEST(WireCodec, RejectsFluidFramesWithBadTriangles) {
  auto frame = testing::sample_fluid_frame();
  frame.triangles[1][2] = 4;  // only 4 nodes: index 4 is out of range
  const auto what = wire_error_of([&] { decode(encode(frame), "fluid"); });
  EXPECT_NE(what.find("triangles[5] = 4 is not one of the 4 nodes"), std::string::npos) << what;

  v1::Envelope env;
  env.ParseFromString(encode(testing::sample_fluid_frame()));
  env.mutable_fluid_frame()->mutable_triangles()->RemoveLast();
  EXPECT_THROW(decode(env.SerializeAsString(), "fluid"), WireError);
}

TEST(WireCodec, RejectsUnknownEnumValues) {
  v1::Envelope env;
  env.ParseFromString(encode(Handshake{"x", "", SolverKind::dem, {}}));
  env.mutable_handshake()->set_kind(static_cast<v1::SolverKind>(7));
  EXPECT_THROW(decode(env.SerializeAsString(), "dem"), WireError);
  env.mutable_handshake()->set_kind(v1::SOLVER_KIND_UNSPECIFIED);
  EXPECT_THROW(decode(env.SerializeAsString(), "dem"), WireError);
}

TEST(WireCodec, RejectsCheckpointRequestsWithoutAPathAndDonesWithANonFiniteTime) {
  EXPECT_EQ(wire_error_of([] { decode(encode(CheckpointRequest{"", false, 0}), "coupler"); }),
            "wire: message from 'coupler' (CheckpointRequest): path is empty");
  EXPECT_EQ(wire_error_of([] { decode(encode(CheckpointDone{"c.h5", std::nan("")}), "dem"); }),
            "wire: message from 'dem' (CheckpointDone): time is not finite (nan)");
}

}  // namespace
}  // namespace cosim::wire
