// Which labels of older gen-data shards the current generator would still give, so that sets
// made before a label-changing behaviour (engine/data/gen_data.h, kGenDataBehaviour) can be
// trained on without their stale examples.
#pragma once

#include <string>

#include "optim/precondition/dataset.h"

namespace shelfplan {

// The "behaviour" of a shard's generator JSON (DatasetInfo::generator); -1 if it has none or
// is not JSON.
int shard_behaviour(const std::string& generator_json);

// Whether an HFVC execution of D.2 `type` made by generator `behaviour` carries the label the
// current generator would give the same parameter. Stale: every HFVC label before 11 (starts
// pressing above the hand's 40 N cap were not refused) and every topple before 13 (the hand
// followed the whole turn, stiff in rotation). The behaviours in between changed pick-and-place
// or which parameters are generated, not how an HFVC parameter executes.
bool hfvc_label_current(int behaviour, const std::string& type);

// The same for one execution record of a shard (pick-and-place records: false).
bool hfvc_label_current(const DatasetInfo& info, const ExecutionRecord& execution);

}  // namespace shelfplan
