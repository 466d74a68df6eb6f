// libFuzzer target: the gmsh .msh 4.1 reader (fem/io/msh) and the extraction of the solid mesh
// from what it read. Any exception other than stiffx::Error, crash, sanitizer report or hang is a
// bug.
#include <cstddef>
#include <cstdint>

#include "core/errors.hpp"
#include "fem/io/msh.hpp"
#include "fuzz/fuzz_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz_input_file(data, size, ".msh");
  try {
    const stiffx::fem::MshFile f = stiffx::fem::read_msh(path);
    (void)stiffx::fem::extract_solid_mesh(f);
  } catch (const stiffx::Error&) {
  }
  return 0;
}
