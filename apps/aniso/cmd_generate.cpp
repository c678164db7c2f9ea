// aniso generate: the structured start meshes of the benchmarks (as ../shared/tools/gen.py).
#include "cli.hpp"
#include "io/mesh_io.hpp"
#include "mesh/generate.hpp"

namespace aniso::cli {

namespace {
struct GenerateArgs {
  std::string shape, output;
  int n = 20;
};
}  // namespace

Command add_generate(CLI::App& root) {
  auto args = std::make_shared<GenerateArgs>();
  CLI::App* app = root.add_subcommand(
      "generate", "write a structured mesh: the unit square (N x N squares, 2 triangles each, edge refs 1-4) "
                  "or the unit cube (N^3 cubes, 6 tetrahedra each, face refs 1-6)");
  app->add_option("shape", args->shape, "square or cube")->required()->check(CLI::IsMember({"square", "cube"}));
  app->add_option("n", args->n, "subdivisions per side")->required()->check(CLI::Range(1, 2000));
  app->add_option("-o,--output", args->output, "output mesh (.mesh, .meshb, .msh, .vtu)")->required();
  return {app, [args] {
            check_output_path(args->output, {".mesh", ".meshb", ".msh", ".vtu"});
            const Mesh m = args->shape == "square" ? square_grid(args->n, args->n)
                                                   : cube_grid(args->n, args->n, args->n);
            write_mesh(args->output, m);
            return static_cast<int>(kDone);
          }};
}

}  // namespace aniso::cli
