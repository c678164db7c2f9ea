#pragma once
/// `mpirun -np K aniso adapt …`: the command line on K processes (issue 17). Rank 0 reads,
/// partitions, merges and writes (parallel/distributed.hpp); every rank, rank 0 included, adapts
/// one part per round. Built with OpenMPI when CMake finds it (ANISO_MPI); MPI is initialised only
/// when the process was started by mpirun, so that `aniso` alone needs no MPI runtime.
///
/// The protocol, rank 0 to rank r: a part (its mesh and metric), answered by the adapted part and
/// its operator counts, or by the error the rank met (its message); at the end "done". A rank
/// whose part is empty answers with the empty part. Any error ends the whole run: the rank that
/// met it prints it and calls MPI_Abort, so mpirun exits non-zero and no rank waits forever.
#include <string>

#include "parallel/distributed.hpp"

namespace aniso::cli {

struct MpiWorld {
  int rank = 0, size = 1;
  bool active = false;  ///< MPI initialised (started by mpirun)
};
const MpiWorld& mpi_world();

/// MPI_Init when started by mpirun (OMPI_COMM_WORLD_SIZE or PMI_SIZE set); else nothing.
void mpi_start(int* argc, char*** argv);
/// MPI_Finalize when initialised.
void mpi_finish();
/// Ends the run on every rank with this exit code (MPI_Abort); returns `code` without MPI.
int mpi_abort(int code);

/// Rank 0's adapter: part r to rank r (r ≥ 1), part 0 here, the adapted parts back.
PartAdapter mpi_part_adapter();
/// `dir/name.ext` → `dir/name.<rank>.ext`: where each rank writes its part (--rank-files).
std::string rank_file_path(const std::string& output, int rank);
/// Ranks ≥ 1: adapt the parts rank 0 sends with `options` until it says done; with `rank_file`
/// not empty, the part of the result rank 0 sends last is written there.
int mpi_worker(const AdaptToMetricOptions& options, const std::string& rank_file);
/// Rank 0, at the end: sends rank r its part r of the result when `parts` is given (to write:
/// --rank-files), then tells every rank that the run is over.
void mpi_release_workers(const std::vector<MeshPart>* parts = nullptr);

}  // namespace aniso::cli
