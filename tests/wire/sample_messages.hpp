// One filled-in instance of every wire message, with values that are exact in binary and distinct per field.
#pragma once

#include "cosim/wire/messages.hpp"

#include <vector>

namespace cosim::wire::testing {

std::vector<ParticleState> sample_states(int n);
Setup sample_setup(int n);
StepRequest sample_step_request(int n);
StepReply sample_step_reply(int n);
FluidFrame sample_fluid_frame();
/// Every message type once.
std::vector<Message> every_message();

}  // namespace cosim::wire::testing
