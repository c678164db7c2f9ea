#pragma once
/// Adaptation by higher-dimensional embedding (HDE, issue 4): make the lifted surface
/// Φ = (x, y, s_f f, s_g f_x, s_g f_y) ⊂ R⁵ uniformly and isotropically meshed with edges of
/// length L. The engine is the planar one; only the length model differs (model/embedding).
///
/// Scales. `scale` > 0 gives s_f = s_g = scale in the units of the data (the form of the HDE
/// papers). By default the lift is made independent of units: with D the largest side of the
/// mesh's bounding box and R the range of f over its vertices, s_f = s0 D/R and s_g = s0 D²/R,
/// so that Φ/D = (X, s0 F, s0 ∇_X F) with X = x/D and F = f/R. s0 is `strength` when
/// `area_ratio` is 0; by default (`area_ratio` κ > 0) s0 is chosen on every cycle so that the
/// lifted area is κ times the planar one: A(s0) = κ |Ω|. A fixed s0 is unit-free but not
/// sharpness-free (H of a layer of width ε grows like 1/ε², so an s0 that suits one layer floods
/// a thinner one with slivers); the area ratio is both, and says directly what fraction of the
/// elements go to the features (about 1 − 1/κ).
///
/// Length. `length` > 0 fixes L. Otherwise L comes from the target count N and the lifted area
/// A = ∫ √det G dx (G the induced metric; see lifted_area): L = √(4A / (√3 N)), the side of N
/// equilateral triangles covering A, corrected on each cycle by √(obtained / asked).
#include <limits>
#include <string>
#include <vector>

#include "adapt/adapt.hpp"
#include "adapt/run.hpp"
#include "adapt/summary.hpp"
#include "core/log.hpp"
#include "core/timer.hpp"
#include "mesh/mesh.hpp"
#include "model/embedding_model.hpp"
#include "model/lift_source.hpp"

namespace aniso {

struct HdeOptions {
  double scale = 0;       ///< s_f = s_g = scale when > 0, else normalised (see above)
  double strength = 0.05;  ///< s0 of the normalised lift when area_ratio is 0
  double area_ratio = 4;   ///< κ: s0 such that the lifted area is κ |Ω| (0: use strength); docs/hde.md
  double length = 0;      ///< target length L in R⁵ when > 0
  double target = 0;      ///< target element count N (when length is 0)
  int cycles = 4;         ///< adaptations, each on the previous mesh (area re-measured)
  double hmin = 0;        ///< planar size floor (0: none); see EmbeddingScales::min_size
  double hausd = 0.01;
  double angle_deg = 45.0;
  bool detect_angles = true;
  bool check_each_phase = false;
  Log log;
};

/// Stretching of a triangle as the ratio of the singular values of the affine map from the
/// equilateral triangle onto it: 1 for an equilateral triangle, r for an equilateral one
/// squeezed by r in one direction (whatever its orientation).
double triangle_anisotropy(const double* a, const double* b, const double* c);

struct HdeCycle {
  Index elements = 0, vertices = 0;
  double s_f = 0;  ///< the weight of f in this cycle's lift
  double length = 0, lifted_area = 0, in_band = 0, quality_min = 0, quality_mean = 0, seconds = 0;
};

struct HdeResult {
  Mesh mesh;
  EmbeddingScales scales;      ///< s_f, s_g and L of the last cycle
  MeshSummary after;           ///< edge lengths and quality in R⁵ (lengths over L)
  double anisotropy_max = 0, anisotropy_mean = 0;  ///< triangle_anisotropy over the triangles
  double sigma_max = 0, sigma_mean = 0;            ///< longest edge over its height (fem's σ)
  std::vector<HdeCycle> cycles;
  PhaseTimes times;
  std::string unmet;  ///< empty when the last cycle's operators settled with ≥ 95% edges in band
};

/// The lifted area ∫ √det G dx: over the triangles of `mesh` by adaptive quadrature of the
/// source, or, for a piecewise-linear source (a P1 field), exactly as the sum of the areas of its
/// own lifted triangles.
double lifted_area(const Mesh& mesh, const LiftSource2& source, double s_f, double s_g);

/// s_f and s_g of `options` for f sampled at the vertices of `mesh` (see the header comment).
EmbeddingScales hde_scales(const Mesh& mesh, const LiftSource2& source, const HdeOptions& options);

/// The strength s0 whose normalised lift (s_f = s0 D/R, s_g = s0 D²/R) has lifted area
/// κ |Ω| over `mesh` (κ > 1), by bisection on log s0 of the sampled A(s0), which increases
/// with s0. Returns 0 when f has no derivative to lift.
double strength_for_area_ratio(const Mesh& mesh, const LiftSource2& source, double D, double R, double kappa);

/// Runs the HDE adaptation of a planar mesh. Throws InputError on bad options.
HdeResult adapt_hde(const Mesh& mesh, const LiftSource2& source, const HdeOptions& options);

/// One cycle of either HDE pipeline after its engine run: the cycle's figures from the run and
/// the new mesh (appended to res.cycles, res.after set, logged at verbosity 1), and on the last
/// cycle the unmet targets. `volume`: tetrahedra in R⁷, else triangles in R⁵.
void finish_hde_cycle(HdeResult& res, HdeCycle cy, const EngineRun& run, bool volume, int cycle, bool last, const Log& log);

/// HDE in R⁷ (hde_3d.cpp): a tetrahedral mesh made uniform on the lift (x, s_f f, s_g ∇f) of a
/// function of x, y, z, by the same rules: s0 such that the lifted volume is κ times the
/// domain's (`area_ratio`, a volume ratio here), L from the target count, L = (6√2 V / N)^(1/3)
/// (N regular tetrahedra of side L fill the lifted volume V), corrected on each cycle by
/// (obtained / asked)^(1/3). The lifted volume is ∫ √det G by a 4-point rule on every tetrahedron.
HdeResult adapt_hde_volume(const Mesh& mesh, const LiftSource<3>& source, const HdeOptions& options);

}  // namespace aniso
