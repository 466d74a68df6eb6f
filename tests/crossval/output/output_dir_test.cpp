// The staged output directory (crossval/output/output_dir.cpp).
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>

#include "core/errors.hpp"
#include "crossval/output/output_dir.hpp"
#include "tests/crossval/output/writer_fixture.hpp"
#include "tests/crossval/test_files.hpp"

using namespace stiffx;
using namespace stiffx::crossval;
using namespace stiffx::test;
namespace fs = std::filesystem;

TEST(OutputDir, OutputDirReplacesThePreviousFolderOnlyOnCommit) {
  const fs::path root = fs::temp_directory_path() / ("stiffx_outdir_" + std::to_string(::getpid()));
  fs::remove_all(root);
  {
    // The previous output: one stiffx wrote (only such a folder is replaced).
    OutputDir d(root.string(), "case");
    d.write("old.txt", "old");
    d.commit();
  }
  {
    OutputDir d(root.string(), "case");
    d.write("new.txt", "new");
    // Not committed: the previous folder stands and the staging folder goes.
  }
  EXPECT_TRUE(fs::exists(root / "case" / "old.txt"));
  EXPECT_FALSE(fs::exists(root / "case" / "new.txt"));
  EXPECT_EQ(std::distance(fs::directory_iterator(root), fs::directory_iterator()), 1);
  {
    OutputDir d(root.string(), "case");
    d.write("new.txt", "new");
    EXPECT_EQ(d.commit(), (root / "case").string());
  }
  EXPECT_FALSE(fs::exists(root / "case" / "old.txt"));
  EXPECT_EQ(read_file((root / "case" / "new.txt").string()), "new");
  EXPECT_EQ(std::distance(fs::directory_iterator(root), fs::directory_iterator()), 1);
  // A parent that is a file: refused with the path in the message, nothing created.
  std::ofstream(root / "file") << "x";
  try {
    OutputDir bad((root / "file").string(), "case");
    FAIL() << "expected Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find((root / "file").string()), std::string::npos);
  }
  write_file_atomic((root / "a.txt").string(), "abc");
  EXPECT_EQ(read_file((root / "a.txt").string()), "abc");
  EXPECT_THROW(write_file_atomic((root / "no" / "such" / "a.txt").string(), "x"), Error);
  fs::remove_all(root);
}
