#pragma once
// Private to the library (yaml-cpp is not part of the public interface): YAML text to a node,
// with the error every loader gives for text that is not YAML.
#include <yaml-cpp/yaml.h>

#include <string>

#include "teleomap/core/error.hpp"

namespace teleomap {

/// Throws InputError "SOURCE:LINE: malformed YAML: ..." when `text` does not parse.
inline YAML::Node parseYamlText(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
}

}  // namespace teleomap
