// CURVE key pairs and the zcert/pyzmq key-file format (curve.hpp).
#include "cosim/wire/curve.hpp"

#include "cosim/wire/errors.hpp"

#include <zmq.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <fstream>
#include <optional>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace cosim::wire {
namespace {

constexpr std::size_t kZ85KeyLength = 40;       // 32 bytes as Z85 text
constexpr std::uintmax_t kMaxKeyFileBytes = 65536;  // a certificate is a few hundred bytes

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& why) {
  throw WireError(file.string() + ": " + why);
}

std::string octal_mode(mode_t mode) {
  char text[8];
  std::snprintf(text, sizeof text, "%04o", static_cast<unsigned>(mode & 07777));
  return text;
}

std::string timestamp() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  ::gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", &utc);
  return text;
}

/// The two keys a certificate may hold, each with the line it came from (for errors).
struct Certificate {
  std::optional<std::string> public_key, secret_key;
  int public_line = 0, secret_line = 0;
};

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

Certificate parse_certificate(const std::filesystem::path& file) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(status)) fail(file, "no such key file");
  if (!std::filesystem::is_regular_file(status)) fail(file, "not a regular file (expected a CURVE key file)");
  const auto size = std::filesystem::file_size(file, ec);
  if (!ec && size > kMaxKeyFileBytes)
    fail(file, "has " + std::to_string(size) + " bytes: not a CURVE key file (a certificate is a few hundred)");
  std::ifstream in(file);
  if (!in) fail(file, std::string("cannot read the key file: ") + std::strerror(errno));

  Certificate cert;
  std::string raw;
  int line_number = 0;
  while (std::getline(in, raw)) {
    ++line_number;
    const std::string line = trim(raw);
    if (line.empty() || line.front() == '#') continue;
    const bool is_public = line.rfind("public-key", 0) == 0;
    const bool is_secret = line.rfind("secret-key", 0) == 0;
    if (!is_public && !is_secret) continue;  // metadata, section names, other ZPL properties
    const std::string where = file.string() + ":" + std::to_string(line_number);
    const auto equals = line.find('=');
    if (equals == std::string::npos) throw WireError(where + ": expected key = \"<40 Z85 characters>\"");
    std::string value = trim(line.substr(equals + 1));
    if (value.size() >= 2 && value.front() == '"' && value.back() == '"') value = value.substr(1, value.size() - 2);
    const char* name = is_public ? "public-key" : "secret-key";
    check_z85_key(value, where + ": " + name);
    auto& slot = is_public ? cert.public_key : cert.secret_key;
    if (slot) throw WireError(where + ": a second " + name);
    slot = value;
    (is_public ? cert.public_line : cert.secret_line) = line_number;
  }
  if (in.bad()) fail(file, std::string("cannot read the key file: ") + std::strerror(errno));
  return cert;
}

void write_file(const std::filesystem::path& file, const std::string& text, mode_t mode) {
  // O_EXCL: never overwrite a key, never follow a planted link. Created with `mode` (less any umask bits), then
  // set to exactly `mode`: a secret is never readable by others, not even between open and chmod.
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, mode);
  if (fd < 0) {
    if (errno == EEXIST) fail(file, "already exists; not overwriting a key (remove it first)");
    fail(file, std::string("cannot create the key file: ") + std::strerror(errno));
  }
  bool ok = ::fchmod(fd, mode) == 0;
  std::size_t written = 0;
  while (ok && written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    ok = n > 0;
    if (ok) written += static_cast<std::size_t>(n);
  }
  const int saved = errno;
  if (::close(fd) != 0) ok = false;
  if (!ok) fail(file, std::string("cannot write the key file: ") + std::strerror(saved));
}

}  // namespace

bool curve_available() { return ::zmq_has("curve") != 0; }

void require_curve() {
  int major = 0, minor = 0, patch = 0;
  ::zmq_version(&major, &minor, &patch);
  if (!curve_available())
    throw WireError("CURVE security is not available: this ZeroMQ (" + std::to_string(major) + "." +
                    std::to_string(minor) + "." + std::to_string(patch) +
                    ") was built without libsodium; install Debian's libzmq5 (built with libsodium)");
}

void check_z85_key(const std::string& key, const std::string& what) {
  if (key.size() != kZ85KeyLength)
    throw WireError(what + " has " + std::to_string(key.size()) + " characters, expected " +
                    std::to_string(kZ85KeyLength) + " (Z85 text of a 32-byte CURVE key)");
  std::array<std::uint8_t, 32> bytes{};
  if (::zmq_z85_decode(bytes.data(), key.c_str()) == nullptr)
    throw WireError(what + " is not valid Z85 text");
}

CurveKeyPair generate_curve_key_pair() {
  require_curve();
  std::array<char, kZ85KeyLength + 1> public_key{}, secret_key{};
  if (::zmq_curve_keypair(public_key.data(), secret_key.data()) != 0)
    throw WireError(std::string("cannot generate a CURVE key pair: ") + ::zmq_strerror(::zmq_errno()));
  return {public_key.data(), secret_key.data()};
}

void write_curve_key_files(const std::filesystem::path& directory, const std::string& name, const CurveKeyPair& keys) {
  if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..")
    throw WireError("key name '" + name + "': expected a plain file name (no '/')");
  check_z85_key(keys.public_key, "the public key");
  check_z85_key(keys.secret_key, "the secret key");
  std::error_code ec;
  if (!std::filesystem::exists(directory, ec)) {
    std::filesystem::create_directories(directory, ec);
    if (ec) fail(directory, "cannot create the key folder: " + ec.message());
    std::filesystem::permissions(directory, std::filesystem::perms::owner_all, ec);
  } else if (!std::filesystem::is_directory(directory, ec)) {
    fail(directory, "not a folder");
  }
  const std::string stamp = "#   ****  Generated on " + timestamp() + " by cosim-granular (coupler keygen)  ****\n";
  const std::string curve_public = "metadata\ncurve\n    public-key = \"" + keys.public_key + "\"\n";
  write_file(directory / (name + ".key"),
             stamp + "#   ZeroMQ CURVE Public Certificate\n"
                     "#   Exchange securely, or use a secure mechanism to verify the contents\n"
                     "#   of this file after exchange.\n\n" + curve_public,
             0644);
  write_file(directory / (name + ".key_secret"),
             stamp + "#   ZeroMQ CURVE **Secret** Certificate\n"
                     "#   DO NOT PROVIDE THIS FILE TO OTHER USERS nor change its permissions.\n\n" + curve_public +
                 "    secret-key = \"" + keys.secret_key + "\"\n",
             0600);
}

std::string read_curve_public_key(const std::filesystem::path& file) {
  const auto cert = parse_certificate(file);
  if (!cert.public_key) fail(file, "no public-key in the key file (expected a CURVE certificate, e.g. from `coupler keygen`)");
  return *cert.public_key;
}

CurveKeyPair read_curve_secret_key(const std::filesystem::path& file) {
  struct stat info {};
  if (::stat(file.c_str(), &info) == 0 && (info.st_mode & 077) != 0)
    fail(file, "the secret key file may be read or written by others (mode " + octal_mode(info.st_mode) +
                   "); run chmod 600 " + file.string());
  const auto cert = parse_certificate(file);
  if (!cert.secret_key) fail(file, "no secret-key in the key file (is it the public NAME.key, not NAME.key_secret?)");
  if (!cert.public_key) fail(file, "no public-key in the secret key file");
  std::array<char, kZ85KeyLength + 1> derived{};
  if (::zmq_curve_public(derived.data(), cert.secret_key->c_str()) != 0)
    fail(file, std::string("cannot derive the public key: ") + ::zmq_strerror(::zmq_errno()));
  if (*cert.public_key != derived.data())
    fail(file, "line " + std::to_string(cert.public_line) + ": the public-key is not the one of the secret-key");
  return {*cert.public_key, *cert.secret_key};
}

std::vector<std::string> read_curve_allow_list(const std::vector<std::filesystem::path>& paths) {
  std::vector<std::string> keys;
  for (const auto& path : paths) {
    std::error_code ec;
    if (!std::filesystem::is_directory(path, ec)) {
      keys.push_back(read_curve_public_key(path));
      continue;
    }
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(path, ec))
      if (entry.path().extension() == ".key") files.push_back(entry.path());
    if (ec) fail(path, "cannot list the key folder: " + ec.message());
    if (files.empty()) fail(path, "the allow-list folder holds no *.key files");
    std::sort(files.begin(), files.end());
    for (const auto& file : files) keys.push_back(read_curve_public_key(file));
  }
  return keys;
}

}  // namespace cosim::wire
