// Encoding of Messages into cosim.proto Envelopes and back, with validation on decode.
#pragma once

#include "cosim/wire/messages.hpp"

#include <cstddef>
#include <string>
#include <string_view>

namespace cosim::wire {

/// Largest message accepted by default: 64 MiB (a fluid frame of ~10^6 nodes).
inline constexpr std::size_t kDefaultMaxMessageBytes = std::size_t{64} << 20;

/// Serializes `message` as an Envelope with protocol_version = kProtocolVersion.
std::string encode(const Message& message);

/// Parses and validates one Envelope received from `peer`.
/// @throws WireError naming `peer` and the message type when the bytes exceed `max_bytes`, do not parse,
///         carry another protocol version or no body, or when the content is inconsistent: per-particle
///         arrays of different lengths, outline offsets not increasing or not matching the vertices, an
///         outline with fewer than 3 vertices, triangle indices out of range, a number that is not finite,
///         dt <= 0, mass or inertia <= 0.
Message decode(std::string_view bytes, std::string_view peer, std::size_t max_bytes = kDefaultMaxMessageBytes);

}  // namespace cosim::wire
