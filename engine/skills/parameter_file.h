#pragma once
// The parameter file `shelfplan params --json` writes and `shelfplan execute --params FILE
// --param K` reads (sim/skill_parameters.h load_generated_parameters): one record per
// parameter, in the perceived object frame, with the perceived pose to rebase them onto the
// simulated object. Format: docs/skills.md.
#include <nlohmann/json.hpp>

#include <string>

#include "engine/skills/skill_parameter.h"

namespace shelfplan {

nlohmann::json parameter_file_json(const ParameterSet& set, const SkillContext& context,
                                   const std::string& task_name);

// One record (the elements of "parameters"), `index` = its position in the set.
nlohmann::json parameter_json(const SkillParameter& parameter, int index);

}  // namespace shelfplan
