// Bad model files are rejected with a clear status, never a crash.
#include <gtest/gtest.h>

#include <filesystem>

#include "optim/precondition/model_file.h"
#include "optim/precondition/trainer.h"
#include "tests/precondition/file_bytes.h"
#include "tests/precondition/synthetic_set.h"
#include "tests/scratch_path.h"

namespace shelfplan::precondition {
namespace {

using testing::read_all;
using testing::write_all;

// Rewrites the checksum so that only the change under test is wrong.
std::string reseal(std::string bytes) {
  const uint64_t h = fnv1a64(bytes.data(), bytes.size() - 8);
  for (int i = 0; i < 8; ++i)
    bytes[bytes.size() - 8 + i] = static_cast<char>((h >> (8 * i)) & 0xff);
  return bytes;
}

// A one-epoch model of `sizes` on a tiny synthetic set, saved to `path`.
void save_tiny_model(const ModelSizes& sizes, const std::string& path) {
  const TrainingSet set = testing::synthetic_set(2, 4, 1);
  TrainOptions o;
  o.sizes = sizes;
  o.epochs = 1;
  o.threads = 1;
  PreconditionModel model;
  ASSERT_TRUE(train_model(set, set, o, &model).ok());
  ASSERT_TRUE(model.save(path).ok());
}

class ModelFileTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    good_ = scratch_path("good.spm");
    save_tiny_model(testing::tiny_sizes(), good_);
  }
  ModelResult load_bytes(const std::string& bytes) {
    const std::string path = scratch_path("bad.spm");
    write_all(path, bytes);
    PreconditionModel m;
    ModelResult r = m.load(path);
    EXPECT_FALSE(m.loaded() && !r.ok());
    EXPECT_NE(r.message.find(path), std::string::npos) << r.message;  // names the file
    return r;
  }
  static std::string good_;
};
std::string ModelFileTest::good_;

TEST_F(ModelFileTest, GoodFileLoads) {
  PreconditionModel m;
  const ModelResult r = m.load(good_);
  EXPECT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(m.loaded());
}

TEST_F(ModelFileTest, MissingFile) {
  PreconditionModel m;
  const ModelResult r = m.load(scratch_path("no_such_model.spm"));
  EXPECT_EQ(r.status, ModelStatus::kMissing);
  EXPECT_FALSE(m.loaded());
}

TEST_F(ModelFileTest, TruncatedAnywhere) {
  const std::string bytes = read_all(good_);
  for (size_t keep :
       {size_t{0}, size_t{5}, size_t{20}, size_t{40}, bytes.size() / 2, bytes.size() - 1}) {
    const ModelResult r = load_bytes(bytes.substr(0, keep));
    EXPECT_TRUE(r.status == ModelStatus::kTruncated || r.status == ModelStatus::kBadMagic)
        << keep << ": " << to_string(r.status) << " " << r.message;
  }
}

TEST_F(ModelFileTest, WrongMagic) {
  std::string bytes = read_all(good_);
  bytes[0] = 'X';
  EXPECT_EQ(load_bytes(bytes).status, ModelStatus::kBadMagic);
  EXPECT_EQ(load_bytes("this is a text file, not a model\n").status, ModelStatus::kBadMagic);
}

TEST_F(ModelFileTest, WrongVersion) {
  std::string bytes = read_all(good_);
  bytes[8] = 99;
  EXPECT_EQ(load_bytes(reseal(bytes)).status, ModelStatus::kBadVersion);
}

TEST_F(ModelFileTest, FlippedByteFailsTheChecksum) {
  std::string bytes = read_all(good_);
  bytes[bytes.size() / 2] ^= 0x10;
  EXPECT_EQ(load_bytes(bytes).status, ModelStatus::kBadChecksum);
}

TEST_F(ModelFileTest, WrongVariantOrSizesAreIncompatible) {
  const std::string bytes = read_all(good_);
  const auto edit = [&](const std::string& from, const std::string& to) {
    std::string b = bytes;
    const size_t at = b.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    b.replace(at, from.size(), to);  // same length: offsets stay valid
    return reseal(b);
  };
  // dyn has 7 outputs: the weights do not fit its head.
  ModelResult r = load_bytes(edit("\"variant\":\"full\"", "\"variant\":\"dyn\" "));
  EXPECT_EQ(r.status, ModelStatus::kIncompatible) << r.message;
  r = load_bytes(edit("\"variant\":\"full\"", "\"variant\":\"fuzz\""));
  EXPECT_EQ(r.status, ModelStatus::kIncompatible) << r.message;
  EXPECT_NE(r.message.find("variant"), std::string::npos);
  r = load_bytes(edit("\"point_width\":16", "\"point_width\":17"));
  EXPECT_EQ(r.status, ModelStatus::kIncompatible) << r.message;
  r = load_bytes(edit("\"centers\":8", "\"centers\":0"));
  EXPECT_EQ(r.status, ModelStatus::kIncompatible) << r.message;
  // Without the field the header describes the older head (no parameter input), which the
  // weights of this file do not fit.
  r = load_bytes(edit("\"param_to_head\":true", "\"param_to_hea_\":true"));
  EXPECT_EQ(r.status, ModelStatus::kIncompatible) << r.message;
  // The joint cloud with the dyn head (whose targets are the object's points) is no model.
  std::string joint_dyn = bytes;
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"\"variant\":\"full\"", "\"variant\":\"dyn\" "},
        {"\"joint_cloud\":false", "\"joint_cloud\":true "}}) {
    const size_t at = joint_dyn.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    joint_dyn.replace(at, from.size(), to);
  }
  r = load_bytes(reseal(joint_dyn));
  EXPECT_EQ(r.status, ModelStatus::kIncompatible) << r.message;
  EXPECT_NE(r.message.find("joint_cloud"), std::string::npos) << r.message;
}

// A model file written before ModelSizes::param_to_head existed has no such field: it loads
// as the head without the parameter.
TEST_F(ModelFileTest, AFileFromBeforeParamToHeadLoads) {
  ModelSizes sizes = testing::tiny_sizes();
  sizes.param_to_head = false;
  const std::string path = scratch_path("old_head.spm");
  save_tiny_model(sizes, path);
  ASSERT_FALSE(::testing::Test::HasFatalFailure());
  std::string bytes = read_all(path);
  const size_t at = bytes.find("\"param_to_head\":false");
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at, 15, "\"param_to_hea_\"");
  write_all(path, reseal(bytes));
  PreconditionModel old;
  const ModelResult r = old.load(path);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_FALSE(old.info().sizes.param_to_head);
}

}  // namespace
}  // namespace shelfplan::precondition
