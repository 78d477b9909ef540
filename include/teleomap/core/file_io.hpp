#pragma once
// Reading an input file whole, with the error every loader gives: the file named, and why.
#include <filesystem>
#include <string>
#include <string_view>

namespace teleomap {

/// The bytes of `file`. Throws InputError "<file>: cannot open <what>" (and ": no such file" when
/// it does not exist or is not a regular file).
std::string readTextFile(const std::filesystem::path& file, std::string_view what = "");

}  // namespace teleomap
