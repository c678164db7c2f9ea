#pragma once
/// Cavity: what an operator's evaluation found, and everything its commit needs.
///
/// Every operator of the engine is gather → evaluate → commit. `Engine::evaluate_*` gathers the
/// local configuration into a Cavity and scores the new one without touching the mesh; the
/// Cavity then holds the outcome (applied, or why not), the worst quality of the new cells, and
/// the data of the change. `Engine::commit` applies an applicable Cavity. There is no state in
/// between: two cavities can be evaluated (a collapse in both directions) and either committed;
/// a cavity is only valid until the mesh next changes.
///
/// The kinds:
///   kSplit     a new vertex `point` on edge (v, w): each cell of `shell` is cut in two;
///   kCollapse  vertex v merges into w: the cells of `ball` (v's) on the edge go, the others get
///              w for v (`deleted` lists the cells on the edge);
///   kMerge     a collapse of v into w with w moved to `point` afterwards (`ball2` is w's ball);
///   kSwap      the cells `old_cells` are replaced by `fresh`, which fill the same region, with
///              the boundary facets `new_facets` (a swap of a boundary edge swaps the surface);
///   kMove      vertex v moves to `point`; `ball` is its ball.
#include <array>
#include <cstdint>
#include <vector>

#include "adapt/operation.hpp"
#include "adapt/shell.hpp"
#include "adapt/simplex_mesh.hpp"

namespace aniso {

/// A cell to create: D + 1 vertices, positively oriented, and a ref.
template <int D>
struct NewCell {
  std::array<Index, D + 1> v;
  int ref = 0;
};

/// A boundary facet a cavity creates (not a facet of its old boundary): vertices (any order),
/// ref and tag.
template <int D>
struct NewFacet {
  std::array<Index, D> v;
  int ref = 0;
  std::uint8_t tag = 0;
};

enum class CavityKind : std::uint8_t { kEmpty, kSplit, kCollapse, kMerge, kSwap, kMove };

template <int D, class Point>
struct Cavity {
  CavityKind kind = CavityKind::kEmpty;
  OpResult outcome = OpResult::kRejectedTopology;
  double quality = 0;           ///< the worst quality of the new cells (when evaluated)
  Index v = kNone, w = kNone;   ///< split: the edge; collapse, merge: v into w; move: v
  Index ridge_other = kNone;    ///< collapse, merge of a ridge vertex: its other ridge neighbour
  bool curved = false;          ///< collapse: the boundary around v is curved (w's direction changes)
  double drift = 0;             ///< collapse on a curved boundary: the drift bound of the new facets
  Point point{};                ///< split: the new vertex; merge: where w goes; move: where v goes
  Index created = kNone;        ///< split: the new vertex, once committed
  int vertex_ref = 0;           ///< split: the new vertex's ref and tags
  std::uint8_t vertex_tag = 0;
  Ball ball, ball2;
  Shell shell;
  std::vector<Index> deleted;
  std::vector<Index> old_cells;
  std::vector<NewCell<D>> fresh;
  std::vector<NewFacet<D>> new_facets;
  /// The new cells' qualities the evaluation computed, for the mesh's cache: move, per cell of
  /// `ball` at `point`; collapse, per cell of `ball` renamed; split (when scored), per cell of
  /// `shell` its a-half and its b-half.
  std::vector<double> cell_quality;

  bool applicable() const { return outcome == OpResult::kApplied; }
  /// Starts an evaluation of the given kind (buffers keep their capacity).
  void reset(CavityKind k) {
    kind = k;
    outcome = OpResult::kRejectedTopology;
    quality = 0;
    v = w = ridge_other = created = kNone;
    curved = false;
    drift = 0;
    vertex_ref = 0;
    vertex_tag = 0;
    deleted.clear();
    old_cells.clear();
    fresh.clear();
    new_facets.clear();
    cell_quality.clear();
  }
  /// Ends the evaluation with `r`; returns *this.
  Cavity& conclude(OpResult r) {
    outcome = r;
    return *this;
  }
};

/// Scratch of replace_cavity.
template <int D>
struct ReplaceScratch {
  struct Facet {
    std::array<Index, D> key;  ///< sorted vertices
    Index slot;                ///< outer slot (old boundary), or new slot (pending new facet)
    int ref;
    std::uint8_t tag;
    bool used;
  };
  std::vector<Facet> outer, pending;
};

/// Replaces the cells `old_cells` by `fresh`, which fill the same region: facets of the new
/// cells are glued to the old cavity's outer facets (keeping their neighbours, refs and tags) or
/// to each other by their vertices; the remaining ones must be listed in `new_facets`. The new
/// cells reuse the old slots and are stamped now. InternalError when the new facets do not
/// close up.
template <int D, int A>
void replace_cavity(SimplexMesh<D, A>& mesh, const std::vector<Index>& old_cells, const std::vector<NewCell<D>>& fresh,
                    const std::vector<NewFacet<D>>& new_facets, ReplaceScratch<D>& scratch);

}  // namespace aniso
