// `shelfplan ensemble --out OUT MODEL MODEL...`: one model file whose p is sigmoid of the mean
// of the given models' calibrated logits (optim/precondition/precondition_model.h). The models are
// typically the same variant trained with other seeds; the ensemble loads wherever one model
// does (every --model option).
#include <cstdio>

#include "engine/cli/command.h"
#include "engine/cli/output.h"
#include "geometry/input_error.h"
#include "optim/precondition/precondition_model.h"

namespace shelfplan::cli {
namespace {

using precondition::ModelResult;
using precondition::PreconditionModel;

class EnsembleCommand : public Command {
 public:
  void configure(CLI::App& app) override {
    app.add_option("models", models_, "Model files (.spm) of one variant, two or more")
        ->required()
        ->expected(2, 64);
    app.add_option("--out", out_, "Ensemble model file to write")->required();
  }

  int run(const CommonOptions& common) override {
    check_output_file(out_, "--out");
    std::vector<PreconditionModel> models;
    for (const std::string& path : models_) {
      PreconditionModel m;
      if (const ModelResult r = m.load(path); !r.ok())
        throw InputError(path, 0, 0, "models", r.message);
      models.push_back(std::move(m));
    }
    PreconditionModel ensemble;
    size_t refused = 0;
    if (const ModelResult r = PreconditionModel::ensemble(std::move(models), &ensemble, &refused);
        !r.ok())
      throw InputError(models_.at(refused), 0, 0, "models", r.message);
    if (const ModelResult r = ensemble.save(out_); !r.ok())
      throw InputError(out_, 0, 0, "--out", r.message);
    Progress(common.quiet).line("wrote " + out_);
    std::printf("ensemble     %s: %d members, variant %s, threshold %.3f\n", out_.c_str(),
                ensemble.members(), precondition::to_string(ensemble.info().variant),
                ensemble.info().threshold);
    return kExitOk;
  }

 private:
  std::vector<std::string> models_;
  std::string out_;
};

}  // namespace

SHELFPLAN_REGISTER_COMMAND(
    EnsembleCommand, "ensemble",
    "Combine precondition models into one file that averages their calibrated logits")

}  // namespace shelfplan::cli
