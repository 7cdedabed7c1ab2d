// ParetoPoint, SolveSummary and NlpIterate as JSON: for pareto.json and for the messages of
// the worker processes (nlohmann writes doubles so that they read back exactly).
#pragma once

#include <nlohmann/json.hpp>

#include "stsopt/pareto.h"
#include "stsopt/solve.h"

namespace stsopt::pareto {

using Json = nlohmann::ordered_json;

Json PointToJson(const ParetoPoint& point);
Json SummaryToJson(const SolveSummary& summary);
Json IterateToJson(const NlpIterate& iterate);

// Throw nlohmann::json::exception on a missing field or a wrong type.
ParetoPoint PointFromJson(const Json& json);
SolveSummary SummaryFromJson(const Json& json);
NlpIterate IterateFromJson(const Json& json);

// A status written by ToString(SolveStatus) / ToString(StartKind); throws
// std::invalid_argument for an unknown name.
SolveStatus StatusFromJson(const Json& json);
StartKind StartKindFromString(const std::string& name);

}  // namespace stsopt::pareto
