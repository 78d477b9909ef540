#include "teleomap/core/data_paths.hpp"

#include <algorithm>
#include <cstdlib>

#include "teleomap/core/error.hpp"

namespace teleomap {

namespace fs = std::filesystem;

fs::path dataDir() {
  if (const char* env = std::getenv("TELEOMAP_DATA_DIR"); env != nullptr && *env != '\0') {
    return fs::path(env);
  }
  return fs::path(TELEOMAP_DEFAULT_DATA_DIR);
}

std::vector<std::string> builtinNames(std::string_view category,
                                      const std::vector<std::string>& extensions) {
  std::vector<std::string> names;
  const fs::path dir = dataDir() / category;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!entry.is_regular_file()) continue;
    const std::string ext = entry.path().extension().string();
    if (std::find(extensions.begin(), extensions.end(), ext) != extensions.end()) {
      names.push_back(entry.path().stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

fs::path resolveDataFile(std::string_view name_or_path, std::string_view category,
                         const std::vector<std::string>& extensions) {
  const fs::path given{std::string(name_or_path)};
  std::error_code ec;
  if (fs::is_regular_file(given, ec)) return given;
  const bool looks_like_name = given.parent_path().empty() && !given.has_extension();
  if (looks_like_name) {
    for (const auto& ext : extensions) {
      fs::path candidate = dataDir() / category / (given.string() + ext);
      if (fs::is_regular_file(candidate, ec)) return candidate;
    }
  }
  std::string known;
  for (const auto& n : builtinNames(category, extensions)) known += (known.empty() ? "" : ", ") + n;
  if (fs::exists(given, ec)) {
    throw InputError(std::string(name_or_path) + ": not a regular file");
  }
  throw InputError(std::string(name_or_path) + ": no such file, and not a built-in " +
                   std::string(category) + " name (built-in: " + (known.empty() ? "none" : known) +
                   ")");
}

}  // namespace teleomap
