#include "engine/data/label_history.h"

#include <nlohmann/json.hpp>

#include "engine/data/gen_data.h"

namespace shelfplan {

int shard_behaviour(const std::string& generator_json) {
  const nlohmann::json j = nlohmann::json::parse(generator_json, nullptr, false);
  if (!j.is_object() || !j.contains("behaviour") || !j["behaviour"].is_number_integer()) return -1;
  return j["behaviour"].get<int>();
}

bool hfvc_label_current(int behaviour, const std::string& type) {
  // 14 changed pick-and-place only.
  static_assert(kGenDataBehaviour == 14,
                "a new gen-data behaviour: say here whether it changes HFVC labels");
  if (behaviour < 11) return false;
  if (behaviour < 13 && type.find("topple") != std::string::npos) return false;
  return behaviour <= kGenDataBehaviour;
}

bool hfvc_label_current(const DatasetInfo& info, const ExecutionRecord& execution) {
  return execution.skill == "hfvc" &&
         hfvc_label_current(shard_behaviour(info.generator), execution.type);
}

}  // namespace shelfplan
