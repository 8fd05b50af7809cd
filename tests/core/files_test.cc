// Whole-file writes and reads.
#include "core/files.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "util/test_util.h"

namespace graspsynth {
namespace {

TEST(FilesTest, WriteThenReadGivesTheSameBytes) {
  const auto dir = testing::FreshTempDir("files");
  const std::string contents = std::string("line 1\nline 2\r\n\0binary", 21) + std::string(100000, 'x');
  WriteFileAtomically(dir / "out.txt", contents);
  EXPECT_EQ(ReadFile(dir / "out.txt"), contents);
  // Overwriting replaces the whole file and leaves no temporary beside it.
  WriteFileAtomically(dir / "out.txt", "short");
  EXPECT_EQ(ReadFile(dir / "out.txt"), "short");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) files += entry.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST(FilesTest, ReadingAMissingFileThrows) {
  const auto dir = testing::FreshTempDir("files_missing");
  EXPECT_THROW(ReadFile(dir / "absent.txt"), std::runtime_error);
}

TEST(FilesTest, WritingIntoAMissingFolderThrows) {
  const auto dir = testing::FreshTempDir("files_nofolder");
  EXPECT_THROW(WriteFileAtomically(dir / "no" / "such" / "folder" / "x.txt", "x"), std::runtime_error);
}

}  // namespace
}  // namespace graspsynth
