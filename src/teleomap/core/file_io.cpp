#include "teleomap/core/file_io.hpp"

#include <fstream>
#include <sstream>

#include "teleomap/core/error.hpp"

namespace teleomap {

std::string readTextFile(const std::filesystem::path& file, std::string_view what) {
  std::string head = file.string();
  head += ": cannot open";
  if (!what.empty()) {
    head += ' ';
    head += what;
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw InputError(head + ": no such file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(head);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace teleomap
