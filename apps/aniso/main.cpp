// aniso: the command-line tool. Maps the library's errors to the documented exit codes.
#include <malloc.h>

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli.hpp"
#include "core/error.hpp"
#include "io/temporaries.hpp"
#include "mpi.hpp"

namespace {
int run(int argc, char** argv);
}

int main(int argc, char** argv) {
  aniso::cli::mpi_start(&argc, &argv);  // under mpirun only
  const int code = run(argc, argv);
  aniso::cli::mpi_finish();
  return code;
}

namespace {

/// An error ends the run: under mpirun on every rank (their exit code non-zero), else with `code`.
int fail(int code) { return aniso::cli::mpi_abort(code); }

int run(int argc, char** argv) {
  using namespace aniso;
  // Large blocks (the mesh's arrays, the background's locator, the writers' buffers) are mapped
  // and unmapped on their own. glibc raises this threshold each time such a block is freed, and
  // then serves the next ones from the heap, which keeps the freed ones resident: peak memory
  // 13% lower on a 400k-tetrahedron run (202 → 175 MB), 11% on a 50k one.
  mallopt(M_MMAP_THRESHOLD, 128 * 1024);
  install_temporary_cleanup();  // an interrupted run leaves no temporary outputs behind
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    args = cli::translate_mmg_arguments(args);
  } catch (const InputError& e) {
    std::fprintf(stderr, "aniso: error: %s\n", e.what());
    return cli::kBadInput;
  }
  CLI::App root{"aniso: anisotropic mesh generation and adaptation (see README.md)", "aniso"};
  root.require_subcommand(1);
#ifdef ANISO_MPI
  root.set_version_flag("--version", "aniso 0.1.0 (MPI: mpirun -np K aniso adapt)");
#else
  root.set_version_flag("--version", "aniso 0.1.0");
#endif
  std::vector<cli::Command> commands = {cli::add_adapt(root), cli::add_stats(root), cli::add_convert(root),
                                        cli::add_render(root), cli::add_demo(root),
                                        cli::add_generate(root), cli::add_metric(root),
                                        cli::add_error(root), cli::add_hde(root), cli::add_solve(root),
                                        cli::add_compare(root)};
  try {
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 parses a reversed vector
    root.parse(reversed);
  } catch (const CLI::ParseError& e) {
    const int code = root.exit(e);
    return code == 0 ? cli::kDone : cli::kBadInput;
  }
  // under mpirun, the commands but adapt run on rank 0 alone
  const cli::MpiWorld& world = cli::mpi_world();
  const std::string who = world.size > 1 ? "aniso (rank " + std::to_string(world.rank) + ")" : "aniso";
  try {
    for (auto& c : commands)
      if (c.app->parsed()) {
        if (world.rank > 0 && c.app->get_name() != "adapt") return cli::kDone;
        return c.run();
      }
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s: error: %s\n", who.c_str(), e.what());
    return fail(cli::kBadInput);
  } catch (const InternalError& e) {
    std::fprintf(stderr, "%s: %s\n", who.c_str(), e.what());
    return fail(cli::kInternal);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: internal error: out of memory\n", who.c_str());
    return fail(cli::kInternal);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s\n", who.c_str(), e.what());
    return fail(cli::kInternal);
  }
  return cli::kBadInput;
}

}  // namespace
