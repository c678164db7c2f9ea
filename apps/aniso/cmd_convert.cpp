// aniso convert: between mesh formats by extension (.mesh .meshb .msh .vtu).
#include "cli.hpp"
#include "io/mesh_io.hpp"

namespace aniso::cli {

namespace {
struct ConvertArgs {
  std::string input, output;
  int verbose = 1;
};
}  // namespace

Command add_convert(CLI::App& root) {
  auto args = std::make_shared<ConvertArgs>();
  CLI::App* app = root.add_subcommand("convert", "convert a mesh between formats, by extension");
  app->add_option("input", args->input, "input mesh (.mesh, .meshb, .msh)")->required();
  app->add_option("output", args->output, "output (.mesh, .meshb, .msh, .vtu)")->required();
  app->add_option("-v,--verbose", args->verbose, "verbosity: -1 silent, 0 warnings and errors only, 1 summary (default), 2 detail");
  return {app, [args] {
            Log log;
            log.verbosity = args->verbose;
            check_output_path(args->output, {".mesh", ".meshb", ".msh", ".vtu"});
            check_output_is_not_input(args->output, args->input);
            const Mesh m = load_mesh(args->input, log);
            write_mesh(args->output, m);
            return static_cast<int>(kDone);
          }};
}

}  // namespace aniso::cli
