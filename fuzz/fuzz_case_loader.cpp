// libFuzzer target: YAML text through the whole case schema to the placed mechanism (load, every
// variant, the pose solve of every pose). Any exception other than stiffx::Error, any crash,
// sanitizer report or hang is a bug; an Error is the loader's refusal and is the expected outcome
// for most inputs.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/errors.hpp"
#include "crossval/case.hpp"
#include "crossval/pose.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace stiffx::crossval;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const Case c = load_case_from_string(text, "fuzz.yaml");
    // The pose solve is a damped Gauss-Newton with an iteration cap: bounded work per pose.
    // Only the first 4 poses: the loader bounds the count, the fuzzer needs fast iterations.
    for (std::size_t i = 0; i < c.poses.size() && i < 4; ++i) (void)solve_pose(c, c.poses[i]);
  } catch (const stiffx::Error&) {
  }
  return 0;
}
