// Reading the case file (crossval/case_input.cpp): YAML syntax, file kinds, size and UTF-8.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>
#include <chrono>
#include <filesystem>
#include <fstream>

#include "core/errors.hpp"
#include "crossval/case.hpp"
#include "crossval/case_input.hpp"
#include "tests/crossval/schema/schema_test_support.hpp"
#include "tests/crossval/test_files.hpp"

using namespace stiffx;
using namespace stiffx::crossval;
using namespace stiffx::test;
namespace fs = std::filesystem;

TEST(CaseInput, YamlSyntaxErrorReportsTheLine) {
  std::string t;
  const InputError e = load_error("poses:\n", "poses: [\n", &t);
  EXPECT_EQ(e.file(), "mutated.yaml");
  EXPECT_GT(e.line(), 0);
}

TEST(CaseInput, CaseFileThatIsAFifoIsRefusedWithoutBlocking) {
  const fs::path fifo = fs::temp_directory_path() / ("stiffx_fifo_" + std::to_string(::getpid()));
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto t0 = std::chrono::steady_clock::now();
  try {
    load_case(fifo.string());
    ADD_FAILURE() << "a FIFO was read";
  } catch (const InputError& e) {
    EXPECT_TRUE(has(e, "FIFO")) << e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0);
  fs::remove(fifo);
}

TEST(CaseInput, DevZeroIsRefusedAsACharacterDevice) {
  try {
    load_case("/dev/zero");
    ADD_FAILURE() << "/dev/zero was read";
  } catch (const InputError& e) {
    EXPECT_TRUE(has(e, "character device")) << e.what();
  }
}

TEST(CaseInput, CaseFileAboveTheSizeLimitIsRefusedWithTheLimit) {
  const fs::path big = fs::temp_directory_path() / ("stiffx_big_" + std::to_string(::getpid()));
  {
    std::ofstream out(big);
    out << read_file(kStewartCase) << "# " << std::string(kMaxCaseFileBytes, 'x') << "\n";
  }
  try {
    load_case(big.string());
    ADD_FAILURE() << "an oversized file was read";
  } catch (const InputError& e) {
    EXPECT_TRUE(has(e, "at most " + std::to_string(kMaxCaseFileBytes) + " bytes")) << e.what();
  }
  fs::remove(big);
}

TEST(CaseInput, InvalidUtf8InATitleIsAnInputError) {
  std::string t;
  const InputError e = load_error("title: ", "title: \xff\xfe ", &t);
  EXPECT_EQ(e.field(), "title");
  EXPECT_TRUE(has(e, "UTF-8")) << e.what();
}

TEST(CaseInput, Utf8ValidatorRejectsOverlongAndSurrogatesAndAcceptsGreek) {
  EXPECT_TRUE(valid_utf8("\xce\xba = 0.9"));     // κ
  EXPECT_FALSE(valid_utf8("\xc0\xaf"));          // overlong '/'
  EXPECT_FALSE(valid_utf8("\xed\xa0\x80"));      // U+D800
  EXPECT_FALSE(valid_utf8("\xf4\x90\x80\x80"));  // above U+10FFFF
  EXPECT_FALSE(valid_utf8("\xe2\x82"));          // truncated
}
