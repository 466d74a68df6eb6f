// A sweep's memory and output are estimated before its first point
// (crossval/output/sweep_size, crossval/apps/sweep_limits): the estimate bounds what a small
// sweep really writes and holds, and a sweep beyond --max-memory or --max-output is refused up
// front with its estimates.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "crossval/case.hpp"
#include "crossval/output/output_dir.hpp"
#include "crossval/output/sweep_size.hpp"
#include "tests/crossval/cli_run.hpp"

namespace fs = std::filesystem;
using namespace stiffx::crossval;
using namespace stiffx::crossval::test_support;

namespace {

const std::string kSmall = kCaseDir + "zhang2018_2rpu_spr_home.yaml";

std::string grid(int n) {
  return "{name: g, grid: {alpha: [-30, 30, " + std::to_string(n) + "], beta: [-30, 30, " +
         std::to_string(n) + "]}, fixed: {z: 853}}";
}

std::array<bool, kModelKindCount> models_of(std::initializer_list<ModelKind> ms) {
  std::array<bool, kModelKindCount> a{};
  for (ModelKind m : ms) a[index_of(m)] = true;
  return a;
}

double folder_bytes(const fs::path& dir) {
  double n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != kOutputMarker) n += static_cast<double>(fs::file_size(e.path()));
  return n;
}

}  // namespace

TEST(SweepLimits, EstimateBoundsTheFilesOfASmallSweep) {
  const fs::path d = scratch_dir("limits_files");
  const Case c = load_case(kSmall, {grid(12)});
  const SweepSize z = estimate_sweep_size(
      c.sweeps.back(), models_of({ModelKind::analytic, ModelKind::beam}), 0, 1, 2);
  std::string out;
  ASSERT_EQ(run_stiffx("sweep '" + kSmall + "' --define '" + grid(12) +
                           "' --models analytic,beam --threads 2 --out out",
                       d, &out),
            0)
      << out;
  const fs::path folder = d / "out" / "zhang2018_2rpu_spr_home_sweep_g";
  const double real = folder_bytes(folder);
  const double html = static_cast<double>(fs::file_size(folder / "report.html"));
  std::cout << "[sweep size] 144 points, analytic + beam: written " << real << " B (report.html "
            << html << " B), estimated " << z.output_bytes << " B (report.html " << z.html_bytes
            << " B)\n";
  EXPECT_GE(z.output_bytes, real);
  EXPECT_GE(z.html_bytes, html);
  EXPECT_LE(z.output_bytes, 4 * real) << "an estimate that far above says little";
  fs::remove_all(d);
}

// The estimate is of the release binary. Under AddressSanitizer the child's RSS is ASan's too:
// shadow memory (1/8 of what is mapped), redzones around every block and the quarantine of freed
// blocks (256 MB by default); the AddressSanitizer documentation gives a typical memory overhead
// of 3x. There the estimate is held to that overhead (measured: 1368 MB against 474 MB).
#if defined(__SANITIZE_ADDRESS__)
constexpr double kSanitizerMemoryFactor = 3, kSanitizerQuarantine = 256e6;
#else
constexpr double kSanitizerMemoryFactor = 1, kSanitizerQuarantine = 0;
#endif

TEST(SweepLimits, EstimateBoundsThePeakMemoryOfASweep) {
  const fs::path d = scratch_dir("limits_memory");
  const Case c = load_case(kSmall, {grid(100)});
  const SweepSize z =
      estimate_sweep_size(c.sweeps.back(), models_of({ModelKind::analytic}), 0, 1, 2);
  std::string out;
  ASSERT_EQ(run_stiffx("sweep '" + kSmall + "' --define '" + grid(100) +
                           "' --models analytic --threads 2 --out out",
                       d, &out),
            0)
      << out;
  rusage ru{};
  ASSERT_EQ(::getrusage(RUSAGE_CHILDREN, &ru), 0);
  const double peak = static_cast<double>(ru.ru_maxrss) * 1024;  // the largest child's
  const double real = folder_bytes(d / "out" / "zhang2018_2rpu_spr_home_sweep_g");
  std::cout << "[sweep size] 10000 points, analytic: peak RSS " << peak / 1e6 << " MB, estimated "
            << z.memory_bytes / 1e6 << " MB; written " << real / 1e6 << " MB, estimated "
            << z.output_bytes / 1e6 << " MB\n";
  EXPECT_GE(kSanitizerMemoryFactor * z.memory_bytes + kSanitizerQuarantine, peak);
  EXPECT_LE(z.memory_bytes, 4 * peak) << "an estimate that far above says little";
  EXPECT_GE(z.output_bytes, real);
  fs::remove_all(d);
}

TEST(SweepLimits, MapBeyondTheOutputLimitIsRefusedUpFrontWithItsEstimates) {
  const fs::path d = scratch_dir("limits_big");
  std::string out;
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(
      run_stiffx("sweep '" + kSmall + "' --define '" + grid(499) + "' --models analytic --out out",
                 d, &out),
      1)
      << out;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // 499 × 499: the loader takes at most 250,000 sweep points per case, its own 81 included.
  std::cout << "[sweep size] 499 x 499 refused in " << s << " s: " << out;
  EXPECT_NE(out.find("249001 points, estimated memory "), std::string::npos) << out;
  EXPECT_NE(out.find("the outputs exceed the limit of 1 GB (--max-output"), std::string::npos)
      << out;
  EXPECT_NE(out.find("nothing was computed"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(d / "out" / "zhang2018_2rpu_spr_home_sweep_g"));
  // Within a stated limit it would run; the memory limit refuses it too.
  EXPECT_EQ(run_stiffx("sweep '" + kSmall + "' --define '" + grid(499) +
                           "' --models analytic --max-output 5 --max-memory 1 --out out",
                       d, &out),
            1)
      << out;
  EXPECT_NE(out.find("the memory exceeds the limit of 1 GB (--max-memory"), std::string::npos)
      << out;
  fs::remove_all(d);
}

TEST(SweepLimits, SolidSweepAboveMaxMemoryIsRefusedFromTheSolidEstimateBeforeMeshing) {
  const fs::path d = scratch_dir("limits_solid");
  std::string out;
  EXPECT_EQ(run_stiffx("sweep '" + kSmall + "' --define '" + grid(3) +
                           "' --models solid --max-memory 0.01 --out out",
                       d, &out),
            1)
      << out;
  EXPECT_NE(out.find("the solid model at point "), std::string::npos) << out;
  EXPECT_NE(out.find("above the limit of 0.01 GB (--max-memory)"), std::string::npos) << out;
  EXPECT_EQ(out.find("points/s"), std::string::npos) << "computed: " << out;
  fs::remove_all(d);
}
