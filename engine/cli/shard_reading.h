#pragma once
// Reading every shard of a gen-data directory for a command, with the progress line and the
// error users get for a bad one (exit 2, naming the file).
#include <functional>
#include <string>

#include "engine/cli/output.h"
#include "optim/precondition/dataset.h"

namespace shelfplan::cli {

// Calls `use` with each shard of `dir` in order (clouds skipped); InputError for a directory
// without shards or an unreadable shard.
void for_each_shard(const std::string& dir, Progress& progress,
                    const std::function<void(const std::string& file, const Dataset&)>& use);

}  // namespace shelfplan::cli
