#pragma once
/// Engine<D, Model>: the one adaptation engine, for every simplex dimension and every length
/// model. It holds the mesh, the model, the boundary policy of the mesh's kind
/// (BoundaryRules<D, A>, boundary.hpp), the validity policy (CellValidity<D, A>, validity.hpp),
/// the options and reusable buffers, and offers the local operators:
///   split (split.hpp), collapse and merge (collapse.hpp), swaps (swap.hpp: the only kernels
///   that differ by dimension), smoothing and compass-search optimisation (smooth.hpp).
/// Each is gather → evaluate → commit: `evaluate_*` fills a Cavity (cavity.hpp) without touching
/// the mesh, `commit` applies it; the `*_edge` / `*_vertex` shorthands do both with the
/// engine's own cavity. The driver (driver.hpp) runs them in named phases.
///
/// Instantiations: ⟨2, MetricModel<2>⟩ (planar metric adaptation), ⟨2, EmbeddingModel<2>⟩ (HDE
/// in R⁵), ⟨3, MetricModel<3>⟩ (tetrahedral metric adaptation).
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "adapt/boundary.hpp"
#include "adapt/cavity.hpp"
#include "adapt/operation.hpp"
#include "adapt/simplex_mesh.hpp"
#include "adapt/validity.hpp"
#include "model/length_model.hpp"

namespace aniso {

/// Thresholds of the operators. Lengths are in the model's unit (1 = ideal edge). Where a
/// default differs by dimension it was tuned per dimension on the reference protocol.
template <int D>
struct EngineOptions {
  double split_length = 1.4142135623730951;     ///< split edges longer than this
  double collapse_length = 0.7071067811865476;  ///< collapse edges shorter than this
  double collapse_max_new_length = 1.41;        ///< a collapse may not make an edge longer
  /// No collapse, merge or swap may leave a worst quality below this (unless it was lower).
  double quality_floor = D == 2 ? 0.02 : 0.1;
  /// A split may not divide the worst quality of its cells by more than 1 / this: a new cell 20
  /// times worse than its parent is near-degenerate (a split point almost in the plane of the
  /// opposite facet in the model), and no later operation repairs it. 0: no such rule. Off in
  /// 3D, measured: at 0.05 it lowered linear-3d's q_min (0.51 → 0.45) for nothing on polar-1.
  double split_quality_ratio = D == 2 ? 0.05 : 0.0;
  double smooth_quality_floor = D == 2 ? 0.5 : 0.4;  ///< a smoothing move for lengths keeps this quality
  double smooth_min_move = 0.02;                     ///< smaller moves (model length) are skipped
  double swap_gain = D == 2 ? 1.02 : 1.01;           ///< a swap must raise the worst quality this much
  /// The anisotropic Delaunay criterion instead of quality for 2D swaps (Bossen–Heckbert). Not
  /// in 3D: a Delaunay tetrahedralisation is full of slivers, tetrahedral swaps go by quality.
  bool delaunay_swap = false;
  /// A ball this good with every edge length in [1/skip_band, skip_band] is not smoothed for
  /// lengths (it has little to gain; 3D, where a ball has ~25 cells). 2 (off) in 2D, where it
  /// cost q_min (linear-2d 0.85 → 0.83, measured).
  double smooth_skip_quality = D == 2 ? 2.0 : 0.5;
  double smooth_skip_band = 1.25;
  /// The compass search of optimize_vertex halves its step from 0.25 while it is above this,
  /// in at most optimize_max_steps steps.
  double optimize_min_step = D == 2 ? 0.25 / 64 : 0.01;
  int optimize_max_steps = D == 2 ? 1000 : 24;
  /// A quality optimisation may not push an edge out of [collapse_length · margin,
  /// split_length / margin] unless it was further out: the margin keeps the edges it moves
  /// clear of the band's ends, where an independent checker's length (the field integrated
  /// along the edge) and the model's (its two ends) disagree by a percent or two. In 3D at 1.02
  /// with the finishing rounds (AdaptOptions::finish_passes): the 3D protocol from 9³, 10³, 11³
  /// kept polar-1 at 94.62% in band on average (94.58% without the margin) and lifted
  /// linear-3d's worst quality from 0.50 to 0.55 on average. In 2D 1.02 lowered linear-2d's
  /// worst quality (0.844 → 0.835 on average over starts 18² … 24²); 1.01 keeps it (0.843 on
  /// average, 0.830 from 20²; in band 99.84–100%) and lifts the turning fields of
  /// tests/acceptance/rotating_2d.sh, measured along their edges: the layers along a curved wall
  /// 96.6–96.8% → 97.2–97.8% in band, the circles and spiral by 0.3–1.7 points.
  double optimize_band_margin = D == 2 ? 1.01 : 1.02;
  BoundaryOptions boundary;
};

/// What a smoothing move aims at.
enum class SmoothGoal { kLength, kQuality };

template <int D, class Model>
class Engine {
 public:
  static constexpr int A = Model::kAmbient;
  static_assert(is_length_model<Model, D>());
  using Mesh = SimplexMesh<D, A>;
  using Point = typename Model::Point;
  using Position = Vec<A>;
  using Rules = BoundaryRules<D, A>;
  using Validity = CellValidity<D, A>;
  using CavityT = Cavity<D, Point>;

  Engine(Mesh& mesh, Model& model, const EngineOptions<D>& options)
      : mesh_(mesh), model_(model), opt_(options), rules_(mesh, options.boundary), min_move_(options.smooth_min_move) {}

  Mesh& mesh() { return mesh_; }
  const Mesh& mesh() const { return mesh_; }
  Model& model() { return model_; }
  const Model& model() const { return model_; }
  Rules& boundary() { return rules_; }
  const EngineOptions<D>& options() const { return opt_; }
  /// The smallest smoothing move worth making now (the driver raises it while the mesh is still
  /// changing a lot: moves there are soon undone by the next splits and collapses).
  void set_smooth_min_move(double m) { min_move_ = m; }

  Point point(Index v) const { return model_.point(v, mesh_.point(v)); }
  double length(Index a, Index b) const { return model_.length(point(a), point(b)); }
  /// Quality of cell c, from the mesh's cache when it is known.
  double quality(Index c) const {
    double& q = mesh_.cquality[c];
    if (q != q) q = compute_quality(c);  // NaN: not known since c last changed
    return q;
  }
  double compute_quality(Index c) const {
    Point p[D + 1];
    const Point* pp[D + 1];
    for (int i = 0; i <= D; ++i) {
      p[i] = point(mesh_.cell(c)[i]);
      pp[i] = &p[i];
    }
    return model_.quality(pp);
  }
  /// Quality of cell c with its local vertex l at p instead.
  double quality_with(Index c, int l, const Point& p) const;
  /// Whether cell c stays valid with its local vertex l at x: positive, and clear of the bulge
  /// of a curved boundary facet opposite l (bulge_room).
  bool valid_with(Index c, int l, const double* x) const {
    const double* now[D + 1];
    const double* moved[D + 1];
    for (int i = 0; i <= D; ++i) now[i] = moved[i] = mesh_.coords(mesh_.cell(c)[i]);
    moved[l] = x;
    if (!Validity::valid(moved, now)) return false;
    const double bulge = facet_bulge(c, l);
    return !(bulge > 0) || room_from_facet(c, l, x) >= kBulgeRoom * bulge;
  }
  /// Room a vertex keeps from a curved boundary facet it faces, in units of the facet's bulge
  /// (the distance from its chord to the reconstructed curve, where a split of it puts the new
  /// vertex). Why: a vertex nearer the chord than the bulge lies between chord and curve, and
  /// every split of that facet then inverts the cell: the facet stays as long as it is for good.
  /// Seen on a boundary layer of 1e-4 along a circle of radius 0.2 (a Gmsh start): chords 0.017
  /// long (bulge 1.9e-4, 4x their length in the metric) with their far vertex 7e-5 from them,
  /// q_min 0.001, and the passes never settled. 1.5: the midpoint split needs 1 (the halves'
  /// chords pass through the curve point), the margin leaves room for the halves' own splits.
  static constexpr double kBulgeRoom = 1.5;
  /// The bulge of cell c's facet opposite its local vertex l when that facet is on a curved
  /// boundary, else 0. Triangles in the plane only: on a surface in space and on tetrahedra the
  /// boundary is reconstructed per facet around the far vertex's side (boundary_surface), and
  /// that rule is not written.
  double facet_bulge(Index c, int l) const {
    if constexpr (D == 2 && A == 2) {
      const Index s = (D + 1) * c + l;
      if (!mesh_.is_boundary_facet(s)) return 0.0;
      const Index a = mesh_.facet_vertex(s, 0), b = mesh_.facet_vertex(s, 1);
      bool straight = true;
      const Position x = rules_.curve_point(a, b, 0.5, &straight);
      if (straight) return 0.0;
      return norm(x - 0.5 * (mesh_.point(a) + mesh_.point(b)));
    } else {
      (void)c, (void)l;
      return 0.0;
    }
  }
  /// Distance from x to the line of cell c's facet opposite l.
  double room_from_facet(Index c, int l, const double* x) const {
    const Index s = (D + 1) * c + l;
    Position f[D];
    for (int j = 0; j < D; ++j) f[j] = mesh_.point(mesh_.facet_vertex(s, j));
    Position px;
    for (int k = 0; k < A; ++k) px[k] = x[k];
    return FacetGeometry<D, A>::distance(px, f);
  }
  bool on_boundary(Index v) const { return (mesh_.vtag[v] & kTagBoundary) != 0; }

  // Evaluations (the mesh untouched) and their commit.
  /// (`hint` in the split and the swaps: a cell that may hold the edge, see gather_shell.)
  CavityT& evaluate_split(Index a, Index b, double fraction, CavityT& cav, Index hint = kNone);
  CavityT& evaluate_collapse(Index v, Index w, CavityT& cav);
  CavityT& evaluate_merge(Index v, Index w, CavityT& cav);
  /// The swap of edge ab: the best retriangulation of its shell (2D: the flip of the quad's
  /// diagonal). With `for_length`, for a short edge: every new edge in the length band and the
  /// worst quality at least `gain` × the old one (and the floor); else the worst quality must
  /// rise by `gain`.
  CavityT& evaluate_swap(Index a, Index b, double gain, bool for_length, CavityT& cav, Index hint = kNone);
  /// 3D, 2 → 3: the two tetrahedra on interior face `face` of c become three around the edge
  /// joining their apexes.
  CavityT& evaluate_face_swap(Index c, int face, CavityT& cav);
  CavityT& evaluate_smooth(Index v, SmoothGoal goal, CavityT& cav);
  CavityT& evaluate_optimize(Index v, SmoothGoal goal, CavityT& cav);
  OpResult commit(CavityT& cav);

  // Shorthands: evaluate with the engine's cavity, commit when applicable.
  OpResult split_edge(Index a, Index b, double fraction = 0.5, Index* new_vertex = nullptr, Index hint = kNone);
  OpResult collapse_edge(Index remove, Index keep) { return apply(evaluate_collapse(remove, keep, cav_)); }
  OpResult merge_edge(Index v, Index w) { return apply(evaluate_merge(v, w, cav_)); }
  OpResult swap_edge(Index a, Index b, Index hint = kNone) {
    return apply(evaluate_swap(a, b, opt_.swap_gain, false, cav_, hint));
  }
  OpResult swap_short_edge(Index a, Index b, double keep) { return apply(evaluate_swap(a, b, keep, true, cav_)); }
  OpResult swap_face(Index c, int face) { return apply(evaluate_face_swap(c, face, cav_)); }
  OpResult smooth_vertex(Index v, SmoothGoal goal = SmoothGoal::kLength) { return apply(evaluate_smooth(v, goal, cav_)); }
  OpResult optimize_vertex(Index v, SmoothGoal goal = SmoothGoal::kQuality) {
    return apply(evaluate_optimize(v, goal, cav_));
  }

  // The rules of a collapse, each on its own (the evaluation runs them in the order below but
  // for the link condition, which it runs second; tests call them one by one).
  /// v may go: it is not fixed; on the boundary, vw lies in a boundary facet (a boundary vertex
  /// slides only along the boundary) and the boundary policy agrees (a ridge vertex only along
  /// its ridge); no cell on the edge has both of its merged facets on the boundary (a pinch).
  OpResult boundary_allows(CavityT& cav);
  /// Every cell of v's ball that stays is valid with w in place of v.
  bool renamed_cells_positive(const CavityT& cav) const;
  /// The common neighbours of v and w are exactly the other vertices of the cells on the edge:
  /// otherwise the collapse would pinch the mesh (an edge, or a facet, twice). For an interior v
  /// positive renamed cells imply it (they tile v's ball, whose boundary then holds every
  /// common neighbour), so it is checked for boundary vertices, where the ball's region changes.
  bool link_condition_holds(CavityT& cav);
  /// No new edge (from w to a neighbour of v that is not a neighbour of w) longer than
  /// collapse_max_new_length.
  bool new_edges_short_enough(const CavityT& cav);
  /// The worst new quality (kept in cav.quality) is above the floor, or above the worst quality
  /// it replaces.
  bool quality_acceptable(CavityT& cav) const;
  /// v is within hausd of the boundary facets that replace its own (through w instead of v),
  /// when they leave their line or plane: on a flat boundary the domain does not change. The
  /// distance counts the drift the facets around v already carry (boundary_drift), so that a
  /// chain of collapses cannot walk the boundary further than hausd from the input's.
  bool stays_within_hausd(CavityT& cav) const;
  /// An upper bound of how far the boundary facets at vertex v are from the input's boundary:
  /// 0 on the input, raised by each collapse on a curved boundary to the distance it removed
  /// plus the drift it inherited, passed to a split's new vertex from its edge's ends. Why: each
  /// collapse checks only its own vertex against the new chord; a wall of radius 0.2 coarsened by
  /// a large field (the randomized stress, hausd 0.01) ended with chords 0.017 from the circle.
  /// Slides along the boundary add none: they stay on the reconstructed curve, and the chords
  /// they lengthen are held within hausd by ball_valid_at (ball_chords_).
  double boundary_drift(Index v) const { return static_cast<size_t>(v) < drift_.size() ? drift_[v] : 0.0; }
  void raise_drift(Index v, double d) {
    if (d > boundary_drift(v)) set_drift(v, d);
  }
  /// Also for a new vertex, whose slot may be a removed vertex's (SimplexMesh reuses them).
  void set_drift(Index v, double d) {
    if (drift_.size() <= static_cast<size_t>(v)) {
      if (!(d > 0)) return;
      drift_.resize(static_cast<size_t>(mesh_.vertex_capacity()) + 1024, 0.0f);
    }
    drift_[v] = static_cast<float>(d);
  }

  /// The distinct vertices of the ball's cells other than `centre`, into `out` (cleared), each
  /// marked with the current generation in vmark (vmark_gen).
  void collect_neighbours(const Ball& b, Index centre, std::vector<Index>& out);

 private:
  OpResult apply(CavityT& cav) { return cav.applicable() ? commit(cav) : cav.outcome; }
  /// Starts a collapse or merge of v into w: v's ball and the cells on the edge, then
  /// boundary_allows (its outcome; kApplied when the evaluation may go on).
  OpResult gather_edge(CavityKind kind, Index v, Index w, CavityT& cav);
  /// Starts a move of v: its ball, its neighbours' points (points_); the ball's worst quality,
  /// or −1 when v is fixed.
  double gather_move(Index v, CavityT& cav);
  /// ball_pos_ for a gathered ball (what ball_quality_at and ball_valid_at read).
  void index_ball(const Ball& ball);
  void commit_split(CavityT& cav);
  void commit_collapse(CavityT& cav);
  void commit_move(CavityT& cav);
  /// The worst quality of the ball gather_move gathered with its vertex at p, stopping once below
  /// stop_below (the other vertices' points are the gathered ones: nothing is loaded again).
  double ball_quality_at(const Point& p, double stop_below) const;
  /// Whether every cell of the ball gather_move gathered stays valid with its centre at x (from
  /// the gathered points: nothing is loaded again).
  bool ball_valid_at(const Position& x, const Position& centre) const {
    const double* now[D + 1];
    const double* moved[D + 1];
    for (const BallCell& bc : ball_pos_) {
      for (int i = 0; i <= D; ++i) now[i] = moved[i] = points_[bc.pos[i]].x.v.data();
      now[bc.centre] = centre.v.data();
      moved[bc.centre] = x.v.data();
      if (!Validity::valid(moved, now)) return false;
      // a move may not bring the vertex nearer a curved facet than kBulgeRoom bulges (nor
      // nearer than it is, for a vertex already short of that room: it may only move away)
      if (bc.bulge > 0) {
        const double room = room_from_facet(bc.cell, bc.centre, x.v.data());
        if (room < kBulgeRoom * bc.bulge && room < room_from_facet(bc.cell, bc.centre, centre.v.data())) return false;
      }
    }
    // a boundary vertex sliding along its curve lengthens one of its chords, whose bulge grows as
    // its length squared: it may not take it (with the drift it carries) beyond hausd. Seen in the
    // randomized stress: a chord of 0.139 on the circle of radius 0.2, 0.0124 from it (hausd 0.01).
    for (const BallChord& ch : ball_chords_) {
      const double len = norm(x - ch.far);
      if (len > ch.length && ch.bulge * (len / ch.length) * (len / ch.length) + ch.drift > opt_.boundary.hausd) return false;
    }
    return true;
  }
  double min_quality(const std::vector<Index>& cells) const {
    double q = 1e300;
    for (Index c : cells) q = std::min(q, quality(c));
    return q;
  }
  /// The smoothing target of the vertex gather_move gathered, at pv (kLength: from the lengths
  /// of its edges now, in lengths_).
  bool smoothing_target(SmoothGoal goal, const Point& pv, Position& target) const;
  /// lengths_[j] = the model length from pv to points_[j]; the sum of their length_deviation.
  double measure_edges(const Point& pv);
  /// Where v goes when moved by d: the boundary policy's point (inside: v + d, or on a surface).
  bool place(Index v, const Ball& ball, const Position& d, Position& x) const {
    return on_boundary(v) ? rules_.place(v, ball, d, x) : rules_.place_interior(v, d, x);
  }
  CavityT& evaluate_swap_2d(Index a, Index b, double gain, bool for_length, CavityT& cav);
  CavityT& evaluate_swap_3d(Index a, Index b, double gain, bool for_length, CavityT& cav);
  /// 3D: the triangulation of a shell's ring polygon (the points in points_) whose worst
  /// tetrahedron over a and under b is best (see swap.hpp).
  struct RingTriangulation {
    static constexpr int kMaxRing = 7;
    int ikj[kMaxRing - 2][3];
    int n = 0;
  };
  double triangulate_ring(const Point& pa, const Point& pb, double q_need, RingTriangulation& out);

  Mesh& mesh_;
  Model& model_;
  EngineOptions<D> opt_;
  Rules rules_;
  double min_move_;
  CavityT cav_;
  ReplaceScratch<D> replace_;
  // scratch of the operators (no allocation in the hot loop once warm)
  std::vector<Index> verts_;
  std::vector<Point> points_;
  /// per points_: the length of its edge to the moved vertex where it is now (measure_edges).
  /// A length in space costs an exponential where the end metrics turn (the middle metric): on
  /// polar-1 the lengths were a third of a run, and each was measured two or three times.
  std::vector<double> lengths_;
  std::vector<int> vpos_;  ///< a neighbour's position in verts_ (set by collect_neighbours)
  /// A cell of the gathered ball: its vertices' positions in points_, and the local index of
  /// the centre (whose pos is a placeholder 0). The centre is put in by index, not picked by a
  /// test per vertex: that test mispredicted and made the planar sweep 10% slower (cachegrind).
  struct BallCell {
    std::array<int, D + 1> pos;
    int centre;
    double bulge;  ///< facet_bulge of the facet opposite the centre (0: none or straight)
    Index cell;
  };
  std::vector<BallCell> ball_pos_;
  /// A curved boundary chord at the centre of the ball index_ball indexed (planar triangles).
  struct BallChord {
    Position far;   ///< its other end
    double length;  ///< its length now
    double bulge;   ///< facet_bulge now
    double drift;   ///< the larger boundary_drift of its ends
  };
  std::vector<BallChord> ball_chords_;
  mutable std::vector<double> ball_q_;  ///< per cell of ball_pos_: its quality at ball_quality_at's last point
  std::vector<std::uint32_t> vmark_;
  std::vector<float> drift_;  ///< boundary_drift per vertex (missing: 0)
  std::uint32_t vmark_gen_ = 0;
};

}  // namespace aniso
