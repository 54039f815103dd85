#include "engine/cli/shard_reading.h"

#include "geometry/input_error.h"

namespace shelfplan::cli {

void for_each_shard(const std::string& dir, Progress& progress,
                    const std::function<void(const std::string& file, const Dataset&)>& use) {
  const std::vector<std::string> files = dataset_shard_files(dir);
  if (files.empty()) throw InputError(dir, 0, 0, "dir", "no shard files (shard-IIIII-of-KKKKK.h5)");
  for (size_t i = 0; i < files.size(); ++i) {
    Dataset d;
    const DatasetStatus st = read_dataset(files[i], &d, {.clouds = false});
    if (!st.ok) {
      // The status names the file already; InputError puts it first itself.
      const std::string prefix = files[i] + ": ";
      const bool named = st.message.rfind(prefix, 0) == 0;
      throw InputError(files[i], 0, 0, "shard",
                       named ? st.message.substr(prefix.size()) : st.message);
    }
    use(files[i], d);
    progress.step(i + 1, files.size(), "shards read");
  }
  progress.done();
}

}  // namespace shelfplan::cli
