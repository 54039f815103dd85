#pragma once
// JSON form of an HFVC command (the `shelfplan hfvc --json` object; keys in docs/hfvc.md).
#include <nlohmann/json.hpp>

#include "optim/hfvc/hfvc_synthesis.h"

namespace shelfplan {

nlohmann::json hfvc_command_to_json(const HfvcCommand& command);

}  // namespace shelfplan
