// CURVE keys (ZeroMQ's CurveZMQ, ZMTP RFC 26): key pairs, key files, and the options that put a channel under
// CURVE. A key is 32 bytes, written as 40 characters of Z85 text (ZeroMQ RFC 32).
//
// Key files are those of CZMQ's zcert and pyzmq's zmq.auth (either tool reads ours, we read theirs):
//   NAME.key         public certificate: `curve` section with `public-key = "<40 Z85 chars>"`; mode 0644
//   NAME.key_secret  secret certificate: the same plus `secret-key = "<40 Z85 chars>"`; mode 0600, and it is
//                    refused when the group or others may read or write it (as ssh does with a private key)
// Lines starting with '#' are comments; other ZPL content (the `metadata` section) is ignored.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace cosim::wire {

/// One CURVE key pair, Z85 text of 40 characters each. secret_key is empty for a public key alone.
struct CurveKeyPair {
  std::string public_key;
  std::string secret_key;
  friend bool operator==(const CurveKeyPair&, const CurveKeyPair&) = default;
};

/// CURVE settings of one channel (channel.hpp). The side that binds is the CURVE server (the solver), the side
/// that connects the client (the coupler).
struct CurveOptions {
  CurveKeyPair own;                          ///< this side's key pair (both halves)
  std::string server_public_key;             ///< connect side: the public key the server must prove it holds
  std::vector<std::string> allowed_clients;  ///< bind side: public keys of the clients let in (by ZAP); no
                                             ///< other client gets through the handshake
};

/// Whether the ZeroMQ library was built with CURVE (libsodium).
bool curve_available();
/// @throws WireError saying so when !curve_available().
void require_curve();

/// A new random key pair. @throws WireError when CURVE is not available.
CurveKeyPair generate_curve_key_pair();

/// Writes DIR/NAME.key (public, mode 0644) and DIR/NAME.key_secret (both halves, mode 0600; created with that
/// mode, never readable by others in between). Creates DIR (mode 0700) if needed. Refuses to overwrite.
/// @throws WireError naming the file that could not be written or already exists.
void write_curve_key_files(const std::filesystem::path& directory, const std::string& name, const CurveKeyPair& keys);

/// Reads the public key of a .key (or .key_secret) file.
/// @throws WireError naming the file: missing, unreadable, no `public-key`, not 40 characters of valid Z85.
std::string read_curve_public_key(const std::filesystem::path& file);

/// Reads both halves of a .key_secret file and checks that they belong together.
/// @throws WireError naming the file: as above, also when the file may be read or written by the group or
///         others, when `secret-key` is missing, or when the public key is not the one of the secret key.
CurveKeyPair read_curve_secret_key(const std::filesystem::path& file);

/// The public keys of an allow-list: each path is a .key file, or a folder whose *.key files are all read.
/// @throws WireError naming the path that is missing, unreadable or invalid, or a folder without *.key files.
std::vector<std::string> read_curve_allow_list(const std::vector<std::filesystem::path>& paths);

/// Checks that `key` is 40 characters of Z85 that decode to 32 bytes; `what` names it in the error.
/// @throws WireError
void check_z85_key(const std::string& key, const std::string& what);

}  // namespace cosim::wire
