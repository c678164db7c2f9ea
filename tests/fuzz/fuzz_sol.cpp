// Fuzzes the field readers (.sol ASCII, .solb binary: ANISO_FUZZ_EXT) against a fixed planar
// mesh of 9 vertices and a tetrahedral one of 8: the counts and dimensions must be checked.
#include "core/error.hpp"
#include "fuzz_common.hpp"
#include "io/mesh_io.hpp"
#include "mesh/generate.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const aniso::Mesh square = aniso::square_grid(2, 2), cube = aniso::cube_grid(1, 1, 1);
  const std::string path = aniso_fuzz::as_file(data, size, ANISO_FUZZ_EXT);
  for (const aniso::Mesh* m : {&square, &cube}) {
    try {
      (void)aniso::read_fields(path, *m);
    } catch (const aniso::InputError&) {
    }
  }
  return 0;
}
