#include "models/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace cobuild::models {
namespace {

TEST(AtomicFile, WritesWholeOrNothing) {
  const std::string path = testing::TempDir() + "/atomic.txt";
  std::string error;
  ASSERT_TRUE(WriteFileAtomically(path, "hello", &error)) << error;
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "hello");
  EXPECT_FALSE(WriteFileAtomically("/nonexistent-dir/x.json", "x", &error));
  EXPECT_FALSE(std::filesystem::exists("/nonexistent-dir/x.json"));
  EXPECT_NE(error.find("cannot create"), std::string::npos);
}

}  // namespace
}  // namespace cobuild::models
