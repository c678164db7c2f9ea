#pragma once
/// The 3D branch of `aniso adapt` (tetrahedral meshes), called by cmd_adapt.cpp once the input
/// is read.
#include <string>
#include <vector>

#include "adapt/adapt_mesh.hpp"
#include "core/timer.hpp"
#include "mesh/mesh.hpp"

namespace aniso::cli {

/// What to write and print after a 3D adaptation.
struct VolumeOutputs {
  std::string input;   ///< the input mesh path (for the summary)
  std::string output;  ///< the output mesh (.mesh/.meshb get a sibling .sol/.solb)
  std::string vtu;     ///< optional .vtu with quality and metric
  std::string svg;     ///< must be empty: pictures are planar
  bool json = false;
  int verbose = 1;
};

/// Adapts the tetrahedral mesh `in` to `metric` (stride 6), writes the outputs all or nothing,
/// prints the summary (text or JSON) and returns the exit code (kDone, or kUnmet with the reason
/// on stderr). `read_seconds` is the time spent reading; `total` started before reading.
int run_adapt_volume(const Mesh& in, std::vector<double> metric, const std::string& metric_source,
                     const AdaptMeshOptions& options, const VolumeOutputs& out, double read_seconds,
                     const Stopwatch& total);

}  // namespace aniso::cli
