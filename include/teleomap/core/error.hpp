#pragma once
// Errors of the library. Validation (loading files, checking tables and scenarios) throws these;
// the real-time path never throws and reports a status instead.
#include <stdexcept>
#include <string>

namespace teleomap {

/// Bad input from a user: a missing or malformed file, an unknown name, an impossible setting.
/// The message names the file (and the line, key or field where known). The CLI exits with 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace teleomap
