// aniso generate: the structured start meshes of the benchmarks (as ../shared/tools/gen.py).
#include "cli.hpp"
#include "io/mesh_io.hpp"
#include "mesh/generate.hpp"
#include "mesh/generate_surface.hpp"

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
      "generate", "write a structured mesh: the unit square (N x N squares, 2 triangles each, edge refs 1-4), "
                  "the unit cube (N^3 cubes, 6 tetrahedra each, face refs 1-6), or a closed surface: the torus R = 1, "
                  "r = 0.25 (4N x N), the unit sphere (6 N^2 squares), the cylinder of radius 1 from z = 0 to 2 with "
                  "flat caps (4N around, 2N along, N rings per cap; refs 1 side, 2 bottom, 3 top)");
  app->add_option("shape", args->shape, "square, cube, torus, sphere or cylinder")
      ->required()
      ->check(CLI::IsMember({"square", "cube", "torus", "sphere", "cylinder"}));
  app->add_option("n", args->n, "subdivisions per side")->required()->check(CLI::Range(1, 2000));
  app->add_option("-o,--output", args->output, "output mesh (.mesh, .meshb, .msh, .vtu)")->required();
  return {app, [args] {
            check_output_path(args->output, {".mesh", ".meshb", ".msh", ".vtu"});
            const int n = args->n;
            const Mesh m = args->shape == "square"   ? square_grid(n, n)
                           : args->shape == "cube"   ? cube_grid(n, n, n)
                           : args->shape == "torus"  ? torus_surface(1.0, 0.25, 4 * n, n)
                           : args->shape == "sphere" ? sphere_surface(1.0, n)
                                                     : cylinder_surface(1.0, 2.0, 4 * n, 2 * n, n);
            write_mesh(args->output, m);
            return static_cast<int>(kDone);
          }};
}

}  // namespace aniso::cli
