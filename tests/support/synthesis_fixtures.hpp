#pragma once
// What the synthesis tests share: a small synthesis (fast enough for the quick tier) and the
// operator's habitual workspace, loaded once per test program.
#include "support/models.hpp"
#include "teleomap/mapping/habitual_workspace.hpp"
#include "teleomap/mapping/table_synthesis.hpp"

namespace teleomap::test {

/// The synthesis defaults with 400 fit samples and 100 held out.
inline mapping::SynthesisOptions quickSynthesis() {
  mapping::SynthesisOptions o;
  o.samples = 400;
  o.test_samples = 100;
  return o;
}

/// data/tables/operator_habitual.yaml on the built-in human arm.
inline const mapping::HabitualWorkspace& operatorHabitual() {
  static const mapping::HabitualWorkspace h = mapping::loadHabitualWorkspace("operator_habitual", &builtinHuman());
  return h;
}

}  // namespace teleomap::test
