#include "fixtures.hpp"

#include <cstdlib>
#include <filesystem>
#include <random>

#include <unistd.h>

namespace aniso::testing {

Mesh two_triangles() { return square_grid(1, 1); }

std::vector<double> isotropic_metric(const Mesh& m, double h) {
  std::vector<double> metric(3 * static_cast<size_t>(m.n_vertices()), 0.0);
  for (Index v = 0; v < m.n_vertices(); ++v) metric[3 * v] = metric[3 * v + 2] = 1 / (h * h);
  return metric;
}

Mesh jiggled_cube(int n, unsigned seed) {
  Mesh m = cube_grid(n, n, n);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.2 / n, 0.2 / n);
  for (Index v = 0; v < m.n_vertices(); ++v) {
    double* p = m.point(v);
    bool inner = true;
    for (int k = 0; k < 3; ++k) inner = inner && p[k] > 0 && p[k] < 1;
    if (inner)
      for (int k = 0; k < 3; ++k) p[k] += u(rng);
  }
  return m;
}

namespace {
namespace fs = std::filesystem;

// Every directory handed out, removed when the test binary exits normally (a crashed run leaves
// its files for inspection). Without this each run left ~35 directories in /tmp.
struct TempDirs {
  std::vector<fs::path> paths;
  ~TempDirs() {
    std::error_code ignored;
    for (const auto& p : paths) fs::remove_all(p, ignored);
  }
};
TempDirs& temp_dirs() {
  static TempDirs dirs;
  return dirs;
}
}  // namespace

std::string temp_dir(const std::string& name) {
  const char* base = std::getenv("TMPDIR");
  fs::path p = fs::path(base ? base : "/tmp") / ("aniso-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  temp_dirs().paths.push_back(p);
  return p.string();
}

}  // namespace aniso::testing
