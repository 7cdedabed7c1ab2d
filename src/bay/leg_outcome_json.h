// A leg's solve outcome as JSON, exactly (doubles read back bit for bit): what a worker process
// sends back, what the journal and a shard's shard.json record.
#pragma once

#include "stsopt/plan.h"
#include "util/worker_processes.h"

namespace stsopt::bay {

// What a leg is before it is solved: its own fields from the bay (move, kind, box, mass, from,
// to) and the alpha; the fields a failed worker still reports.
LegResult UnsolvedLeg(const BayLeg& leg, double alpha);

// The solve's outcome only (status .. path); the leg's own fields are the bay's.
util::Json LegOutcomeToJson(const LegResult& result);
// `leg` (UnsolvedLeg) with the outcome of `json`; throws nlohmann::json::exception when a field
// is missing or of the wrong type, std::invalid_argument for an unknown status.
LegResult LegOutcomeFromJson(LegResult leg, const util::Json& json);

}  // namespace stsopt::bay
