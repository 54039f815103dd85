// Strict YAML reading: what yaml-cpp accepts silently (a repeated key, a second document, a
// directory or FIFO given as the file) is an InputError with the file, line and column.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "geometry/input_error.h"
#include "geometry/input_file.h"
#include "geometry/yaml_fields.h"
#include "shelfplan/source_dir.h"

namespace shelfplan {
namespace {

InputError error_of(const std::string& text) {
  try {
    load_yaml_string(text, "t.yaml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return InputError("", 0, 0, "", "");
}

TEST(YamlFields, ADuplicateKeyIsAnErrorAtItsSecondOccurrence) {
  const InputError e = error_of("a: 1\nb: 2\na: 3\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.column(), 1);
  EXPECT_EQ(e.field(), "a");
  EXPECT_NE(e.message().find("duplicate key (first given at line 1)"), std::string::npos);
}

TEST(YamlFields, ADuplicateKeyDeepInsideNamesItsPath) {
  const InputError e = error_of("object:\n  list:\n    - {x: 1, y: 2, x: 3}\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.field(), "object.list[0].x");
}

TEST(YamlFields, ASecondDocumentIsAnError) {
  const InputError e = error_of("a: 1\n---\nb: 2\n");
  EXPECT_EQ(e.line(), 2);  // the `---` that starts it
  EXPECT_NE(e.message().find("second YAML document"), std::string::npos);
}

// hfvc_problem_fuzz's finding (tests/fuzz/findings/): yaml-cpp's LoadAll looped forever on it.
TEST(YamlFields, TheFuzzFindingThatHungLoadAllIsRejected) {
  EXPECT_THROW(
      load_yaml_file(SHELFPLAN_SOURCE_DIR "/tests/fuzz/findings/hfvc_problem_timeout_1.yaml"),
      InputError);
}

TEST(YamlFields, OneDocumentWithMarkersIsFine) {
  EXPECT_NO_THROW(load_yaml_string("---\na: 1\nb: {c: 2, d: 3}\n...\n", "t.yaml"));
  // The same key in different mappings is no duplicate.
  EXPECT_NO_THROW(load_yaml_string("a: {x: 1}\nb: {x: 2}\n", "t.yaml"));
}

TEST(YamlFields, AnAliasBombIsRefusedNotExpanded) {
  std::string text = "a0: &a0 [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\n";
  for (int i = 1; i < 12; ++i)
    text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [*a" + std::to_string(i - 1) +
            ", *a" + std::to_string(i - 1) + ", *a" + std::to_string(i - 1) + ", *a" +
            std::to_string(i - 1) + "]\n";
  const InputError e = error_of(text);  // 10 * 4^11 nodes if walked naively
  EXPECT_NE(e.message().find("too large"), std::string::npos);
}

TEST(InputFile, ADirectoryOrFifoIsNotAnInputFile) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("shelfplan_input_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "task.yaml");
  try {
    load_yaml_file((dir / "task.yaml").string());
    ADD_FAILURE() << "a directory was read";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("is a directory, expected a regular file"), std::string::npos);
  }
  // A FIFO would block an ifstream forever; it must be refused before it is opened.
  const std::string fifo = (dir / "fifo.yaml").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THROW(read_input_file(fifo), InputError);
  EXPECT_THROW(read_input_file((dir / "missing.yaml").string()), InputError);
  std::ofstream((dir / "ok.yaml").string()) << "a: 1\n";
  EXPECT_EQ(read_input_file((dir / "ok.yaml").string()), "a: 1\n");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace shelfplan
