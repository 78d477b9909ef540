#pragma once
// Private to the library: the `safety:` block as a YAML node, so that a scenario's errors name
// the scenario file's own lines (parseSafetySettings takes the block as text).
#include <yaml-cpp/yaml.h>

#include <string>

#include "teleomap/cycle/safety_settings.hpp"

namespace teleomap::cycle {

/// parseSafetySettings on a node parsed by parseYamlText (a null or missing node: the defaults).
SafetySettings parseSafetySettingsNode(const YAML::Node& block, const std::string& source,
                                       const safety::RigFile* base_rig = nullptr);

}  // namespace teleomap::cycle
