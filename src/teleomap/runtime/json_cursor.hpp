#pragma once
// The allocation-free JSON cursor of the datagram decoders (protocol.cpp): the operator's and
// the robot's datagrams are flat objects, parsed in the control cycle.
#include <array>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <string_view>

namespace teleomap::runtime::detail {

// A strict parser for the one flat JSON object of the input protocol. It never allocates: the
// general-purpose JSON libraries do, and this runs in the control cycle.
class JsonCursor {
 public:
  JsonCursor(const char* begin, const char* end) : p_(begin), end_(end) {}

  void skipSpace() {
    while (p_ < end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\n' || *p_ == '\r')) ++p_;
  }
  bool consume(char c) {
    skipSpace();
    if (p_ < end_ && *p_ == c) {
      ++p_;
      return true;
    }
    return false;
  }
  bool peek(char c) {
    skipSpace();
    return p_ < end_ && *p_ == c;
  }
  // A string without escapes (our keys and values have none); returns its view.
  bool string(std::string_view& out) {
    if (!consume('"')) return false;
    const char* start = p_;
    while (p_ < end_ && *p_ != '"') {
      if (*p_ == '\\' || static_cast<unsigned char>(*p_) < 0x20) return false;
      ++p_;
    }
    if (p_ >= end_) return false;
    out = std::string_view(start, static_cast<std::size_t>(p_ - start));
    ++p_;
    return true;
  }
  bool number(double& out) {
    skipSpace();
    const char* start = p_;
    while (p_ < end_ && (std::strchr("+-.0123456789eE", *p_) != nullptr) && *p_ != '\0') ++p_;
    if (p_ == start) return false;
    const auto res = std::from_chars(start, p_, out);
    return res.ec == std::errc() && res.ptr == p_;
  }
  bool unsignedInteger(std::uint64_t& out) {
    skipSpace();
    const char* start = p_;
    while (p_ < end_ && *p_ >= '0' && *p_ <= '9') ++p_;
    if (p_ == start) return false;
    const auto res = std::from_chars(start, p_, out);
    return res.ec == std::errc() && res.ptr == p_;
  }
  // A bare word such as null.
  bool literal(std::string_view word) {
    skipSpace();
    if (static_cast<std::size_t>(end_ - p_) < word.size() || std::memcmp(p_, word.data(), word.size()) != 0) return false;
    p_ += word.size();
    return true;
  }
  bool atEnd() {
    skipSpace();
    return p_ == end_;
  }

 private:
  const char* p_;
  const char* end_;
};

inline bool hexBytes(std::string_view hex, std::array<std::uint8_t, 16>& out) {
  if (hex.size() != 2 * out.size()) return false;
  for (std::size_t i = 0; i < hex.size(); ++i) {
    const char ch = hex[i];
    int v = -1;
    if (ch >= '0' && ch <= '9') v = ch - '0';
    else if (ch >= 'a' && ch <= 'f') v = ch - 'a' + 10;
    else if (ch >= 'A' && ch <= 'F') v = ch - 'A' + 10;
    if (v < 0) return false;
    if (i % 2 == 0) out[i / 2] = static_cast<std::uint8_t>(v << 4);
    else out[i / 2] = static_cast<std::uint8_t>(out[i / 2] | v);
  }
  return true;
}

}  // namespace teleomap::runtime::detail
