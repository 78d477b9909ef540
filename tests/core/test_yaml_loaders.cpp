// Issue 22, items 9, 14 and 18: every YAML loader reads through one helper (core/yaml_text.hpp)
// that refuses duplicate keys at any depth (naming both lines), text that is not UTF-8 (naming
// line and byte) and a list or a mapping where a single value belongs (naming key and line).
// Before it, yaml-cpp kept both pairs of a duplicated key (some loaders used the first, others
// the last), passed latin-1 bytes on to the JSON writer (exit 1), and said "bad conversion".
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "support/models.hpp"
#include "teleomap/core/error.hpp"
#include "teleomap/cycle/safety_settings.hpp"
#include "teleomap/mapping/habitual_workspace.hpp"
#include "teleomap/mapping/mapping_table.hpp"
#include "teleomap/mapping/robot_profile.hpp"
#include "teleomap/safety/rig_file.hpp"
#include "teleomap/sim/scenario.hpp"
#include "teleomap/sim/scene.hpp"
#include "support/paths.hpp"

namespace {

using Loader = std::function<void(const std::string& yaml)>;

struct Kind {
  const char* name;
  Loader load;
  std::string valid;       // loads
  std::string duplicate;   // a key given twice at the top level
  std::string nested_dup;  // a key given twice inside a nested mapping
  std::string dup_message, nested_message;
  std::string nested_value, nested_value_message;  // a list or a mapping where a value belongs
};

std::string errorOf(const Loader& load, const std::string& yaml) {
  try {
    load(yaml);
  } catch (const teleomap::InputError& e) {
    return e.what();
  }
  return "";
}

std::vector<Kind> kinds() {
  const auto& slave = teleomap::test::builtinSlave();
  const auto& human = teleomap::test::builtinHuman();
  const std::string rows = "rows:\n  - {master: 1, slave: 1, k: 1}\n";
  return {
      {"scenario",
       [](const std::string& y) {
         (void)teleomap::sim::loadScenarioFromString(y, "f.yaml", teleomap::test::testDataDir() + "/scenarios");
       },
       "motion: kite\nrate: 100\n", "motion: kite\nrate: 100\nrate: 200\n",
       "motion: kite\nsafety:\n  kappa: 4\n  kappa: 8\n", "f.yaml:3: key 'rate' given twice (first on line 2)",
       "f.yaml:4: key 'kappa' given twice (first on line 3)", "motion: kite\nscene: {a: 1}\n",
       "f.yaml:2: scene: expected a single value, not a mapping"},
      {"safety block",
       [](const std::string& y) { (void)teleomap::cycle::parseSafetySettings(y, "f.yaml"); }, "kappa: 4\n",
       "law: ramp\nkappa: 4\nkappa: 8\n", "law: ramp\nkappa: {a: 1, a: 2}\n",
       "f.yaml:3: key 'kappa' given twice (first on line 2)", "f.yaml:2: key 'a' given twice (first on line 2)",
       "kappa: [4]\n", "f.yaml:1: safety.kappa: expected a single value, not a list"},
      {"scene",
       [](const std::string& y) { (void)teleomap::sim::loadSceneFromString(y, "f.yaml"); },
       "obstacles:\n  - {type: sphere, center: [0.5, 0, 0.5], radius: 0.1}\n",
       "name: a\nname: b\nobstacles: []\n",
       "obstacles:\n  - type: sphere\n    center: [0.5, 0, 0.5]\n    radius: 0.1\n    radius: 0.2\n",
       "f.yaml:2: key 'name' given twice (first on line 1)", "f.yaml:5: key 'radius' given twice (first on line 4)",
       "name: [a]\nobstacles: []\n", "f.yaml:1: name: expected a plain name, not a list or a mapping"},
      {"robot profile",
       [&slave](const std::string& y) { (void)teleomap::mapping::loadRobotProfileFromString(y, "f.yaml", slave); },
       "tip: tool_link\n", "tip: tool_link\ntip: wrist_link\n",
       "gripper:\n  joint: finger\n  closed: 0\n  open: 0.04\n  open: 0.05\n",
       "f.yaml:2: key 'tip' given twice (first on line 1)", "f.yaml:5: key 'open' given twice (first on line 4)",
       "tip: {a: 1}\n", "f.yaml:1: tip must be a link name"},
      {"mapping table",
       [&slave, &human](const std::string& y) {
         (void)teleomap::mapping::loadMappingTableFromString(y, "f.yaml", slave, &human);
       },
       "name: t\n" + rows, "name: t\nname: u\n" + rows, "name: t\nrows:\n  - {master: 1, slave: 1, k: 1, k: 2}\n",
       "f.yaml:2: key 'name' given twice (first on line 1)", "f.yaml:3: key 'k' given twice (first on line 3)",
       "name: t\nmaster_model: [human_right_arm]\n" + rows,
       "f.yaml:2: master_model: expected a single value, not a list"},
      {"habitual workspace",
       [&slave, &human](const std::string& y) {
         (void)teleomap::mapping::loadHabitualWorkspaceFromString(y, "f.yaml", &human, &slave);
       },
       "slave:\n  base_yaw: {range: [-1, 1]}\n", "name: a\nname: b\nslave:\n  base_yaw: {range: [-1, 1]}\n",
       "slave:\n  base_yaw: {range: [-1, 1]}\n  base_yaw: {range: [-2, 2]}\n",
       "f.yaml:2: key 'name' given twice (first on line 1)", "f.yaml:3: key 'base_yaw' given twice (first on line 2)",
       "slave:\n  base_yaw: {range: [-1, 1], source: {a: b}}\n",
       "f.yaml:2: slave.base_yaw.source: expected a single value, not a mapping"},
      {"rig file",
       [](const std::string& y) { (void)teleomap::safety::loadRigFromString(y, "f.yaml"); }, "sensors_per_ring: 8\n",
       "sensors_per_ring: 8\nsensors_per_ring: 6\n", "link_segments:\n  upper_link: upper_arm\n  upper_link: forearm\n",
       "f.yaml:2: key 'sensors_per_ring' given twice (first on line 1)",
       "f.yaml:3: key 'upper_link' given twice (first on line 2)", "include_fixed_links: [true]\n",
       "f.yaml:1: include_fixed_links: expected a single value, not a list"},
  };
}

TEST(YamlLoaders, EveryLoaderRefusesDuplicateKeysNamingBothLines) {
  for (const Kind& k : kinds()) {
    SCOPED_TRACE(k.name);
    EXPECT_EQ(errorOf(k.load, k.valid), "");
    const std::string top = errorOf(k.load, k.duplicate);
    EXPECT_NE(top.find(k.dup_message), std::string::npos) << top;
    const std::string nested = errorOf(k.load, k.nested_dup);
    EXPECT_NE(nested.find(k.nested_message), std::string::npos) << nested;
  }
}

TEST(YamlLoaders, EveryLoaderRefusesTextThatIsNotUtf8NamingLineAndByte) {
  for (const Kind& k : kinds()) {
    SCOPED_TRACE(k.name);
    // A latin-1 comment on line 2, after the valid text's first line.
    const std::size_t eol = k.valid.find('\n');
    const std::string text = k.valid.substr(0, eol + 1) + "# caf\xe9\n" + k.valid.substr(eol + 1);
    const std::string msg = errorOf(k.load, text);
    EXPECT_NE(msg.find("f.yaml:2: byte 6 of the line (0xE9) is not UTF-8 text"), std::string::npos) << msg;
    // The same in UTF-8 is fine.
    EXPECT_EQ(errorOf(k.load, k.valid.substr(0, eol + 1) + "# caf\xc3\xa9\n" + k.valid.substr(eol + 1)), "");
  }
}

TEST(YamlLoaders, EveryLoaderNamesTheKeyAndLineOfANestedValue) {
  for (const Kind& k : kinds()) {
    SCOPED_TRACE(k.name);
    const std::string msg = errorOf(k.load, k.nested_value);
    EXPECT_NE(msg.find(k.nested_value_message), std::string::npos) << msg;
  }
}

TEST(YamlLoaders, KeysThatAreNotNamesAndAliasBombsAreRefused) {
  for (const Kind& k : kinds()) {
    SCOPED_TRACE(k.name);
    const std::string msg = errorOf(k.load, "[a, b]: 1\n" + k.valid);
    EXPECT_NE(msg.find("f.yaml:1: a key must be a plain name, not a list or a mapping"), std::string::npos) << msg;
    // Nine levels of ten aliases each name 10^9 nodes: refused by count, not walked.
    std::string bomb = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
    for (int i = 1; i <= 9; ++i) {
      const std::string n = std::to_string(i);
      bomb += "a";
      bomb += n;
      bomb += ": &a";
      bomb += n;
      bomb += " [";
      for (int j = 0; j < 10; ++j) {
        if (j > 0) bomb += ", ";
        bomb += "*a";
        bomb += std::to_string(i - 1);
      }
      bomb += "]\n";
    }
    const std::string big = errorOf(k.load, bomb + k.valid);
    EXPECT_NE(big.find("YAML nodes (aliases?)"), std::string::npos) << big;
    // An alias inside its own anchor makes yaml-cpp build a cycle: refused by depth, not walked forever.
    const std::string cycle = errorOf(k.load, "loop: &a [*a]\n" + k.valid);
    EXPECT_NE(cycle.find("f.yaml:1: nested more than 64 levels deep"), std::string::npos) << cycle;
  }
}

}  // namespace
