#include "teleomap/runtime/auth.hpp"

#include <sodium.h>

#include <cctype>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "teleomap/core/error.hpp"
#include "teleomap/core/file_io.hpp"

namespace teleomap::runtime {

static_assert(crypto_auth_BYTES == kAuthTagBytes);
static_assert(crypto_auth_KEYBYTES == 32);

namespace {
void ensureSodium() {
  static const int ok = sodium_init();
  if (ok < 0) throw std::runtime_error("libsodium failed to initialise");
}
}  // namespace

AuthKey loadAuthKey(const std::filesystem::path& file) {
  std::string hex;
  for (char ch : readTextFile(file, "key file")) {
    if (!std::isspace(static_cast<unsigned char>(ch))) hex.push_back(ch);
  }
  AuthKey key{};
  std::size_t len = 0;
  if (hex.size() != 64 ||
      sodium_hex2bin(key.data(), key.size(), hex.data(), hex.size(), nullptr, &len, nullptr) != 0 ||
      len != key.size()) {
    throw InputError(file.string() + ": a key file holds 64 hexadecimal characters (32 bytes)");
  }
  return key;
}

Authenticator::Authenticator(const AuthKey& key) : key_(key) { ensureSodium(); }

bool Authenticator::verify(std::span<const std::uint8_t> datagram,
                           std::span<const std::uint8_t>& payload) const {
  if (datagram.size() < kAuthTagBytes) return false;
  const std::size_t n = datagram.size() - kAuthTagBytes;
  if (crypto_auth_verify(datagram.data() + n, datagram.data(), n, key_.data()) != 0) return false;
  payload = datagram.first(n);
  return true;
}

std::size_t Authenticator::sign(std::span<const std::uint8_t> payload,
                                std::span<std::uint8_t> out) const {
  if (out.size() < payload.size() + kAuthTagBytes) return 0;
  std::memmove(out.data(), payload.data(), payload.size());
  crypto_auth(out.data() + payload.size(), out.data(), payload.size(), key_.data());
  return payload.size() + kAuthTagBytes;
}

}  // namespace teleomap::runtime
