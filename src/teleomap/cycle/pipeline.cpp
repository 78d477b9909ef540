#include "teleomap/cycle/pipeline.hpp"

namespace teleomap::cycle {

std::string_view toString(SafetyLevel level) {
  switch (level) {
    case SafetyLevel::Free: return "free";
    case SafetyLevel::Caution: return "caution";
    case SafetyLevel::Stop: return "stop";
    case SafetyLevel::PartlyBlind: return "partly_blind";
    case SafetyLevel::Blind: return "blind";
  }
  return "unknown";
}

}  // namespace teleomap::cycle
