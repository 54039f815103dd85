#include "geometry/image_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace shelfplan {
namespace {

namespace fs = std::filesystem;

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

class ImageWrite : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("shelfplan_image_io_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// Images and clouds are written under a temporary name and renamed: a write that fails half-way
// (here libpng refuses the image after the file was opened) leaves the previous file as it was
// and no temporary behind; a successful one replaces it whole.
TEST_F(ImageWrite, WritesAreAtomic) {
  const fs::path png = dir_ / "labels.png";
  ASSERT_TRUE(write_label_png(png, 4, 3, std::vector<uint8_t>(12, 1)).ok);
  const std::string before = read_all(png);
  ASSERT_GT(before.size(), 8u);
  EXPECT_EQ(before.substr(1, 3), "PNG");

  // Wider than libpng's user limit: png_set_IHDR fails after the output was opened.
  const int too_wide = 2000000;
  const WriteStatus failed = write_label_png(png, too_wide, 1, std::vector<uint8_t>(too_wide, 1));
  EXPECT_FALSE(failed.ok);
  EXPECT_FALSE(failed.message.empty());
  EXPECT_EQ(read_all(png), before);
  EXPECT_EQ(names_in(dir_), std::vector<std::string>{"labels.png"});

  // A successful write replaces the file whole, again leaving nothing else.
  ASSERT_TRUE(write_label_png(png, 8, 2, std::vector<uint8_t>(16, 2)).ok);
  EXPECT_NE(read_all(png), before);
  const fs::path ply = dir_ / "cloud.ply";
  ASSERT_TRUE(write_ply(ply, {Eigen::Vector3d(1, 2, 3)}, {SegmentLabel::kObject}).ok);
  EXPECT_EQ(read_all(ply).rfind("ply\n", 0), 0u);
  EXPECT_EQ(names_in(dir_), (std::vector<std::string>{"cloud.ply", "labels.png"}));
}

// A link planted at the target is replaced, never written through.
TEST_F(ImageWrite, ReplacesALinkInsteadOfFollowingIt) {
  const fs::path victim = dir_ / "victim.txt", link = dir_ / "depth.png";
  { std::ofstream(victim) << "keep"; }
  fs::create_symlink(victim, link);
  ASSERT_TRUE(write_label_png(link, 2, 2, std::vector<uint8_t>(4, 3)).ok);
  EXPECT_EQ(read_all(victim), "keep");
  EXPECT_FALSE(fs::is_symlink(link));
  EXPECT_EQ(read_all(link).substr(1, 3), "PNG");
}

TEST_F(ImageWrite, MissingDirectoryIsAStatus) {
  const WriteStatus s = write_label_png(dir_ / "no" / "such.png", 2, 2, std::vector<uint8_t>(4, 3));
  EXPECT_FALSE(s.ok);
  EXPECT_NE(s.message.find("no"), std::string::npos);
}

}  // namespace
}  // namespace shelfplan
