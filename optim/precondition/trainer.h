#pragma once
// Training of the precondition network (Adam, class-balanced binary cross-entropy, dyn: ADD loss
// on positives), validation every epoch, the best epoch kept, then Platt calibration and the
// decision threshold fitted on the validation set. No torch in this header.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "optim/precondition/precondition_model.h"
#include "optim/precondition/training_set.h"

namespace shelfplan::precondition {

// How the Adam step size changes over the epochs.
enum class LearningRateSchedule {
  kConstant,  // learning_rate throughout
  kCosine,    // half a cosine from learning_rate (epoch 1) down to final_lr_fraction of it
};
const char* to_string(LearningRateSchedule schedule);  // "constant", "cosine"
std::optional<LearningRateSchedule> parse_lr_schedule(const std::string& name);

struct TrainOptions {
  ModelVariant variant = ModelVariant::kFull;
  ModelSizes sizes;
  int epochs = 20;
  int batch_size = 64;
  double learning_rate = 1e-3;
  double weight_decay = 0.0;
  LearningRateSchedule lr_schedule = LearningRateSchedule::kConstant;
  double final_lr_fraction = 0.02;  // cosine: the last epoch's rate over learning_rate
  double dyn_weight = 1.0;          // weight of the ADD loss (in units of 0.1 m) against the BCE
  uint64_t seed = 0;
  // 1: measured under the shared load here, 2 threads trained 4.6x slower (OpenMP spinning
  // against other processes); see docs/learning.md.
  int threads = 1;
  std::string trained_on;  // written into the model's header, with the best epoch appended
  // Called after every epoch with the model of the best epoch so far (e.g. to save it).
  std::function<void(const struct EpochReport&, const PreconditionModel& best)> on_epoch;
  // Called every few batches: (examples done in this epoch, examples per epoch, running loss).
  std::function<void(int epoch, size_t done, size_t total, double loss)> on_batch;
};

struct EpochReport {
  int epoch = 0;  // 1-based
  double train_loss = 0, train_accuracy = 0;
  double validation_loss = 0, validation_accuracy = 0;  // balanced BCE, accuracy at p = 0.5
  double validation_add_m = 0;  // dyn: mean ADD of the predicted reached pose on positives
  double seconds = 0;
  bool best = false;  // lowest validation objective so far (BCE, + dyn_weight * ADD for dyn)
};

// The learning rate of a 1-based epoch under opt's schedule.
double epoch_learning_rate(const TrainOptions& opt, int epoch);

enum class TrainStatus { kOk, kBadInput };

struct TrainResult {
  TrainStatus status = TrainStatus::kOk;
  std::string message;
  std::vector<EpochReport> epochs;
  int best_epoch = 0;
  double seconds = 0;
  bool ok() const { return status == TrainStatus::kOk; }
};

// Trains on `train`, validates on `validation`; `model` gets the best epoch's weights with the
// calibration and threshold fitted on `validation`. Same options and data -> same model.
TrainResult train_model(const TrainingSet& train, const TrainingSet& validation,
                        const TrainOptions& options, PreconditionModel* model);

// Raw logits (and dyn outputs) of a trained model on every example of `set`, batched by scene.
// Used by calibration and by tests.
std::vector<double> raw_logits(const PreconditionModel& model, const TrainingSet& set);

// Platt scaling: a, b minimising the (unweighted) BCE of sigmoid(a * logit + b).
void fit_platt(const std::vector<double>& logits, const std::vector<bool>& labels, double* a,
               double* b);

}  // namespace shelfplan::precondition
