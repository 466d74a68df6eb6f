// libFuzzer target: the CalculiX .dat displacement reader (fem/io/ccx). Any exception other than
// stiffx::Error, crash, sanitizer report or hang is a bug.
#include <cstddef>
#include <cstdint>

#include "core/errors.hpp"
#include "fem/io/ccx.hpp"
#include "fuzz/fuzz_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz_input_file(data, size, ".dat");
  try {
    (void)stiffx::fem::read_ccx_dat_displacements(path);
  } catch (const stiffx::Error&) {
  }
  return 0;
}
