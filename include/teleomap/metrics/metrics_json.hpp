#pragma once
// The metrics as JSON, with undefined values as null (never 0): one layout for `map`, `sim`,
// `demo`, `report` and a serve log (documented in docs/mapping.md, "Metrics").
#include <nlohmann/json.hpp>

#include "teleomap/metrics/operator_metrics.hpp"

namespace teleomap::metrics {

nlohmann::json toJson(const Maybe& value, double multiplier = 1.0);
nlohmann::json toJson(const PathFeel& feel);
nlohmann::json toJson(const RunMetrics& run);

}  // namespace teleomap::metrics
