// Fuzzes the mesh readers by extension: ANISO_FUZZ_EXT (compile definition) is .mesh (Medit
// ASCII), .meshb (Medit binary), .msh (Gmsh 2.2 / 4.1, ASCII and binary) or .stl.
#include "core/error.hpp"
#include "fuzz_common.hpp"
#include "io/mesh_io.hpp"
#include "io/stl.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = aniso_fuzz::as_file(data, size, ANISO_FUZZ_EXT);
  try {
    const std::string ext = ANISO_FUZZ_EXT;
    if (ext == ".stl")
      (void)aniso::read_stl(path);
    else
      (void)aniso::read_mesh(path);
  } catch (const aniso::InputError&) {
  }
  return 0;
}
