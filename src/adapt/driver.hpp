#pragma once
/// The driver's phases (adapt.hpp), templated on the dimension and the length model, and the
/// driver itself. Instantiated in adapt.cpp.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "adapt/adapt.hpp"
#include "adapt/collapse.hpp"
#include "adapt/smooth.hpp"
#include "adapt/split.hpp"
#include "adapt/swap.hpp"

namespace aniso {

namespace phases {

struct EdgeCandidate {
  double length;
  Index a, b;
  Index cell;  ///< a cell that held the edge when it was collected (a hint: it may have changed)
};

/// An edge to try a swap on: no length (the swaps go in the order of collection), so half an
/// EdgeCandidate's 24 bytes — the list holds every edge of the mesh at the first round.
struct EdgeAt {
  Index a, b;
  Index cell;  ///< a cell that held the edge when it was collected (a hint)
};

/// Reusable buffers of the phases.
template <int D, class Point>
struct Buffers {
  std::vector<EdgeCandidate> cand;
  std::vector<EdgeAt> edges;
  std::vector<std::uint64_t> keys;
  std::vector<Index> verts;
  std::vector<std::uint32_t> mark;
  Cavity<D, Point> first, second;  ///< the two directions of a collapse
};

/// Stamp at which each phase last started: a phase only looks at what changed since.
struct Stamps {
  std::uint32_t split = 0, collapse = 0, swap = 0, smooth = 0, quality = 0, length = 0;
};

/// The edges of the cells changed since `since` whose model length passes `keep`, each once
/// (a < b), sorted by length: longest first when `longest_first`, else shortest first (ties in
/// the order of collection, so that runs are reproducible). `maybe(la, lb)` is a cheap pre-test
/// on the two endpoint densities (the length lies between them), so that the full length is
/// computed for candidates only. In 3D, where an edge is seen from every cell around it, the
/// lengths are computed per cell and the candidates made unique afterwards: cheaper than making
/// every edge unique first.
template <class Engine, class Maybe, class Keep>
void collect_edges(Engine& eng, std::uint32_t since, Maybe maybe, Keep keep, bool longest_first,
                   std::vector<EdgeCandidate>& cand) {
  constexpr int D = Engine::Mesh::kDim;
  const auto& m = eng.mesh();
  const auto& model = eng.model();
  cand.clear();
  auto consider = [&](const typename Engine::Point& pa, const typename Engine::Point& pb, Index a, Index b, Index c) {
    const auto d = pb.x - pa.x;
    if (!maybe(model.local_length(pa, d), model.local_length(pb, d))) return;
    const double l = model.length(pa, pb);
    if (keep(l)) cand.push_back({l, std::min(a, b), std::max(a, b), c});
  };
  for (Index c = 0; c < m.cell_capacity(); ++c) {
    if (!m.alive_cell(c) || !m.changed_since(c, since)) continue;
    const Index* p = m.cell(c);
    typename Engine::Point q[D + 1];
    for (int i = 0; i <= D; ++i) q[i] = eng.point(p[i]);
    for (int e = 0; e < Simplex<D>::kEdges; ++e) {
      if constexpr (D == 2) {
        const Index s = 3 * c + e, nb = m.c2c[s];  // each facet once: from its lower slot
        if (nb != kNone && nb < s && m.changed_since(slot_cell<2>(nb), since)) continue;
      }
      const int i = Simplex<D>::kEdge[e][0], j = Simplex<D>::kEdge[e][1];
      consider(q[i], q[j], p[i], p[j], c);
    }
  }
  if constexpr (D == 3) {
    auto by_pair = [](const EdgeCandidate& x, const EdgeCandidate& y) { return x.a < y.a || (x.a == y.a && x.b < y.b); };
    std::sort(cand.begin(), cand.end(), by_pair);
    cand.erase(std::unique(cand.begin(), cand.end(),
                           [](const EdgeCandidate& x, const EdgeCandidate& y) { return x.a == y.a && x.b == y.b; }),
               cand.end());
  }
  std::stable_sort(cand.begin(), cand.end(), [&](const EdgeCandidate& x, const EdgeCandidate& y) {
    return longest_first ? x.length > y.length : x.length < y.length;
  });
}

/// The collapse of edge ab in the direction that leaves the better worst quality, among those
/// that apply and leave more than `above`; nullptr when neither does.
template <class Engine, class Buf>
typename Engine::CavityT* better_collapse(Engine& eng, Index a, Index b, double above, Buf& buf) {
  auto& ab = eng.evaluate_collapse(a, b, buf.first);
  auto& ba = eng.evaluate_collapse(b, a, buf.second);
  const bool ok_a = ab.applicable() && ab.quality > above, ok_b = ba.applicable() && ba.quality > above;
  if (!ok_a && !ok_b) return nullptr;
  return ok_a && (!ok_b || ab.quality >= ba.quality) ? &ab : &ba;
}

/// One round of splits of the edges longer than the limit, longest first (see
/// AdaptOptions::max_pieces_length and progressive_split).
template <class Engine, class Buf, class Opt>
long split_round(Engine& eng, std::uint32_t& since, OpCounts& counts, Buf& buf, const Opt& opt) {
  auto& m = eng.mesh();
  const std::uint32_t start = m.next_stamp();
  const double limit = eng.options().split_length;
  collect_edges(eng, since, [&](double la, double lb) { return std::max(la, lb) > limit; },
                [&](double l) { return l > limit; }, true, buf.cand);
  long applied = 0;
  // the round stops at `progressive` times the longest edge it could split (an edge that cannot
  // be split, e.g. a required one, holds nothing back)
  double cut = 0;
  bool left_over = false;
  for (const EdgeCandidate& c : buf.cand) {
    // the cell limit (AdaptOptions::max_cells) holds within a round too: one round can triple
    // a mesh (seen: 23k cells to 68k on a field with no unit mesh)
    if (c.length < cut || (opt.max_cells > 0 && m.n_cells() > opt.max_cells)) {
      left_over = true;
      break;
    }
    const int pieces = c.length > opt.max_pieces_length ? 2 : std::max(2, static_cast<int>(std::lround(c.length)));
    Index from = c.a, hint = c.cell;
    for (int left = pieces; left >= 2; --left) {
      Index v = kNone;
      const OpResult r = eng.split_edge(from, c.b, 1.0 / left, &v, hint);
      if (r == OpResult::kRejectedTopology) break;  // split away by an earlier candidate
      counts.add(r);
      if (r != OpResult::kApplied) break;
      if (cut == 0 && opt.progressive_split > 0) cut = std::max(limit, opt.progressive_split * c.length);
      ++applied;
      from = v;
      hint = eng.mesh().v2c[v];
    }
  }
  // the edges left for a later round keep their cells on the list: `since` stays
  if (!left_over) since = start;
  return applied;
}

/// Collapses of the edges shorter than the limit, shortest first, in the direction that leaves
/// the better worst quality; else, where a plain collapse would make a long edge, the merge at
/// the midpoint; else the swap of the short edge for lengths.
template <class Engine, class Buf, class Opt>
long collapse_round(Engine& eng, std::uint32_t& since, OpCounts& counts, Buf& buf, const Opt& opt) {
  auto& m = eng.mesh();
  const std::uint32_t start = m.next_stamp();
  const double limit = eng.options().collapse_length;
  collect_edges(eng, since, [&](double la, double lb) { return std::min(la, lb) < limit; },
                [&](double l) { return l < limit; }, false, buf.cand);
  since = start;
  long applied = 0;
  for (const EdgeCandidate& c : buf.cand) {
    if (!m.alive_vertex(c.a) || !m.alive_vertex(c.b)) continue;
    if (eng.length(c.a, c.b) >= limit) continue;  // an end moved since (or the edge is gone)
    auto* best = better_collapse(eng, c.a, c.b, -1e300, buf);
    OpResult r = buf.first.outcome;  // why a → b was refused, unless something below applies
    if (best)
      r = eng.commit(*best);
    else if (opt.merge &&
             (buf.first.outcome == OpResult::kRejectedLength || buf.second.outcome == OpResult::kRejectedLength) &&
             eng.evaluate_merge(c.a, c.b, buf.first).applicable())
      r = eng.commit(buf.first);  // both ends into the midpoint
    else if (opt.short_swap_keep > 0 && eng.swap_short_edge(c.a, c.b, opt.short_swap_keep) == OpResult::kApplied)
      r = OpResult::kApplied;  // swapped away: the shell without it has every edge in band
    counts.add(r);
    if (r == OpResult::kApplied) ++applied;
  }
  return applied;
}

/// 3D: the first 2 → 3 swap of an interior face of c that applies (c is then gone).
template <class Engine>
bool swap_a_face(Engine& eng, Index c, OpCounts& counts) {
  const auto& m = eng.mesh();
  for (int f = 0; f < 4; ++f) {
    if (m.c2c[4 * c + f] == kNone || m.is_boundary_facet(4 * c + f)) continue;
    const OpResult r = eng.swap_face(c, f);
    counts.add(r);
    if (r == OpResult::kApplied) return true;
  }
  return false;
}

/// Swap rounds over the cells changed since the last round that are worse than `below`: their
/// edges, then (3D) their faces, until none applies or `max_rounds`.
template <class Engine, class Buf>
long swap_rounds(Engine& eng, std::uint32_t& since, OpCounts& counts, int max_rounds, double below, Buf& buf) {
  constexpr int D = Engine::Mesh::kDim;
  auto& m = eng.mesh();
  long total = 0;
  for (int round = 0; round < max_rounds; ++round) {
    const std::uint32_t start = m.next_stamp();
    auto poor = [&](Index c) { return below > 1.0 || eng.quality(c) < below; };
    buf.edges.clear();
    if constexpr (D == 2) {
      // The first round lists every edge of the mesh: sized exactly, not grown by doubling, whose
      // last copy holds the old and the new buffer at once (measured: the run's memory peak in
      // 2D, 9.4 MB of 26.6 at 100k triangles). Counting is a pass without sorting in 2D.
      size_t n = 0;
      for_each_changed_edge(m, since, poor, [&](Index, Index, Index, int) { ++n; }, buf.keys);
      if (buf.edges.capacity() < n) {
        buf.edges = {};
        buf.edges.reserve(n);
      }
    }
    for_each_changed_edge(m, since, poor, [&](Index a, Index b, Index c, int) { buf.edges.push_back({a, b, c}); }, buf.keys);
    long applied = 0;
    for (const EdgeAt& e : buf.edges) {
      if (!m.alive_vertex(e.a) || !m.alive_vertex(e.b)) continue;
      const OpResult r = eng.swap_edge(e.a, e.b, e.cell);
      if (r == OpResult::kRejectedTopology) continue;  // gone, or a shell too large to try
      counts.add(r);
      applied += r == OpResult::kApplied;
    }
    if constexpr (D == 3) {
      for (Index c = 0; c < m.cell_capacity(); ++c) {
        // cells made in this round carry `start`: they wait for the next round
        if (!m.alive_cell(c) || !m.changed_since(c, since) || m.changed_since(c, start) || !poor(c)) continue;
        applied += swap_a_face(eng, c, counts);
      }
    }
    since = start;
    total += applied;
    if (applied == 0) break;
  }
  return total;
}

/// The vertices of the cells changed since `since` (and worse than `below` when below ≤ 1),
/// each once, into buf.verts.
template <class Engine, class Buf>
void changed_vertices(Engine& eng, std::uint32_t since, double below, Buf& buf) {
  constexpr int D = Engine::Mesh::kDim;
  auto& m = eng.mesh();
  const std::uint32_t gen = m.stamp;
  buf.verts.clear();
  buf.mark.resize(m.vertex_capacity(), 0);
  for (Index c = 0; c < m.cell_capacity(); ++c) {
    if (!m.alive_cell(c) || !m.changed_since(c, since)) continue;
    if (below <= 1.0 && !(eng.quality(c) < below)) continue;
    for (int i = 0; i <= D; ++i) {
      const Index v = m.cell(c)[i];
      if (buf.mark[v] == gen) continue;
      buf.mark[v] = gen;
      buf.verts.push_back(v);
    }
  }
}

/// move(v) for each vertex still there; the number applied.
template <class Engine, class Move>
long move_each(Engine& eng, const std::vector<Index>& verts, OpCounts& counts, Move move) {
  long applied = 0;
  for (Index v : verts) {
    if (!eng.mesh().alive_vertex(v)) continue;
    const OpResult r = move(v);
    counts.add(r);
    applied += r == OpResult::kApplied;
  }
  return applied;
}

/// One smoothing sweep over the vertices of the cells changed since the last sweep (with
/// `below` ≤ 1, only those of cells worse than `below`).
template <class Engine, class Buf>
long smooth_sweep(Engine& eng, SmoothGoal goal, std::uint32_t& since, OpCounts& counts, Buf& buf, double below = 2.0) {
  auto& m = eng.mesh();
  const std::uint32_t start = m.next_stamp();
  changed_vertices(eng, since, below, buf);
  since = start;
  return move_each(eng, buf.verts, counts, [&](Index v) { return eng.smooth_vertex(v, goal); });
}

/// Compass-search length optimisation of the ends of the edges still out of the band, in the
/// cells changed since the last such round.
template <class Engine, class Buf>
long length_round(Engine& eng, std::uint32_t& since, OpCounts& counts, Buf& buf) {
  auto& m = eng.mesh();
  const std::uint32_t start = m.next_stamp();
  const double lo = eng.options().collapse_length, hi = eng.options().split_length;
  collect_edges(eng, since, [&](double la, double lb) { return std::min(la, lb) < lo || std::max(la, lb) > hi; },
                [&](double l) { return l < lo || l > hi; }, false, buf.cand);
  since = start;
  long applied = 0;
  for (const EdgeCandidate& c : buf.cand)
    for (Index v : {c.a, c.b}) {
      if (!m.alive_vertex(v)) continue;
      const double l = eng.length(c.a, c.b);
      if (l >= lo && l <= hi) break;  // brought into the band by a neighbour's move
      const OpResult r = eng.optimize_vertex(v, SmoothGoal::kLength);
      counts.add(r);
      applied += r == OpResult::kApplied;
    }
  return applied;
}

/// The worst cells one by one: swaps of their edges (and faces), quality optimisation of their
/// vertices, and as a last resort the collapse of their shortest edge when that raises the local
/// worst quality.
template <class Engine, class Buf>
long sliver_round(Engine& eng, double below, OpCounts& swaps, OpCounts& smooths, OpCounts& collapses, Buf& buf) {
  constexpr int D = Engine::Mesh::kDim;
  auto& m = eng.mesh();
  buf.verts.clear();
  for (Index c = 0; c < m.cell_capacity(); ++c)
    if (m.alive_cell(c) && eng.quality(c) < below) buf.verts.push_back(c);
  long applied = 0;
  for (Index c : buf.verts) {
    if (!m.alive_cell(c) || !(eng.quality(c) < below)) continue;
    Index p[D + 1];
    for (int i = 0; i <= D; ++i) p[i] = m.cell(c)[i];
    bool done = false;
    for (const auto& e : Simplex<D>::kEdge) {
      const OpResult r = eng.swap_edge(p[e[0]], p[e[1]]);
      if (r == OpResult::kRejectedTopology) continue;
      swaps.add(r);
      if ((done = r == OpResult::kApplied)) break;
    }
    if constexpr (D == 3) done = done || swap_a_face(eng, c, swaps);
    for (int i = 0; i <= D && !done; ++i) {
      const OpResult r = eng.optimize_vertex(p[i], SmoothGoal::kQuality);
      smooths.add(r);
      done = r == OpResult::kApplied && !(m.alive_cell(c) && eng.quality(c) < below);
    }
    if (!done) {
      // the shortest edge, in the direction that leaves the better worst quality
      int best = 0;
      double lbest = 1e300;
      for (int e = 0; e < Simplex<D>::kEdges; ++e) {
        const double l = eng.length(p[Simplex<D>::kEdge[e][0]], p[Simplex<D>::kEdge[e][1]]);
        if (l < lbest) {
          lbest = l;
          best = e;
        }
      }
      if (auto* cav = better_collapse(eng, p[Simplex<D>::kEdge[best][0]], p[Simplex<D>::kEdge[best][1]], eng.quality(c), buf)) {
        collapses.add(eng.commit(*cav));
        done = true;
      }
    }
    applied += done;
  }
  return applied;
}

/// Compass-search optimisation of the vertices of the cells worse than `below`.
template <class Engine, class Buf>
long optimize_worst(Engine& eng, double below, OpCounts& counts, Buf& buf) {
  eng.mesh().next_stamp();
  changed_vertices(eng, 0, below, buf);
  return move_each(eng, buf.verts, counts, [&](Index v) { return eng.optimize_vertex(v, SmoothGoal::kQuality); });
}

}  // namespace phases

template <int D, class Model>
AdaptResult adapt(SimplexMesh<D, Model::kAmbient>& mesh, Model& model, const AdaptOptions<D, Model::kAmbient>& opt) {
  AdaptResult res;
  Engine<D, Model> eng(mesh, model, opt.engine);
  eng.boundary().classify();
  phases::Buffers<D, typename Model::Point> buf;
  phases::Stamps since;
  auto phase = [&](const char* name, auto&& body) {
    Stopwatch sw;
    const long n = body();
    res.times.add(name, sw.seconds());
    if (opt.after_phase) opt.after_phase(mesh, name);
    return n;
  };
  auto log_line = [&](const char* format, auto... values) {
    if (opt.log.verbosity < 2) return;
    char line[200];
    std::snprintf(line, sizeof line, format, values...);
    opt.log.info(2, line);
  };
  // Refine and coarsen with the mesh kept well shaped in between: swaps and a smoothing sweep
  // after every round of splits and collapses keep the next round's lengths meaningful.
  eng.set_smooth_min_move(opt.refine_min_move);
  Stopwatch pass_clock, run_clock;
  double next_progress = 2.0;
  int quiet_passes = 0;
  for (int pass = 0; pass < opt.max_passes; ++pass) {
    res.passes = pass + 1;
    const long ns = !opt.insert ? 0 : phase("split", [&] { return phases::split_round(eng, since.split, res.split, buf, opt); });
    const long nc =
        !opt.insert ? 0 : phase("collapse", [&] { return phases::collapse_round(eng, since.collapse, res.collapse, buf, opt); });
    const long nw = !opt.swap ? 0 : phase("swap", [&] {
      return phases::swap_rounds(eng, since.swap, res.swap, opt.refine_swap_rounds, opt.refine_swap_below, buf);
    });
    const long nm = !opt.move ? 0 : phase("smooth", [&] {
      return phases::smooth_sweep(eng, SmoothGoal::kLength, since.smooth, res.smooth, buf);
    });
    log_line("pass %2d: %7ld splits %7ld collapses %7ld swaps %7ld moves, %d cells (%.2f s)", pass + 1, ns, nc, nw, nm,
             mesh.n_cells(), pass_clock.seconds());
    pass_clock.restart();
    // a long run says where it is, every 2 s or so (the per-pass lines above are verbosity 2)
    if (opt.log.verbosity == 1 && run_clock.seconds() >= next_progress) {
      char line[120];
      std::snprintf(line, sizeof line, "adapting: pass %d, %lld cells, %.0f s", pass + 1, static_cast<long long>(mesh.n_cells()), run_clock.seconds());
      opt.log.info(1, line);
      next_progress = run_clock.seconds() + 2.0;
    }
    // Settled: nothing left to split or collapse, or only a handful of edges trading places
    // (a split and a collapse of the same few edges) for several passes in a row.
    if (opt.max_cells > 0 && mesh.n_cells() > opt.max_cells) {
      res.hit_max_cells = true;
      break;
    }
    quiet_passes = ns + nc <= opt.settle_fraction * mesh.n_cells() ? quiet_passes + 1 : 0;
    if ((ns == 0 && nc == 0) || quiet_passes >= opt.settle_passes) {
      res.converged = true;
      break;
    }
  }
  // Polish: lengths first, then the worst elements. The quality sweeps see every vertex the
  // first time (their stamp starts at 0).
  eng.set_smooth_min_move(opt.engine.smooth_min_move);
  for (int k = 0; k < opt.polish_passes; ++k) {
    const long nw =
        !opt.swap ? 0 : phase("swap", [&] { return phases::swap_rounds(eng, since.swap, res.swap, 3, opt.polish_swap_below, buf); });
    const long nm = !opt.move ? 0 : phase("smooth", [&] {
      return phases::smooth_sweep(eng, SmoothGoal::kLength, since.smooth, res.smooth, buf) +
             phases::smooth_sweep(eng, SmoothGoal::kQuality, since.quality, res.smooth, buf, opt.quality_smooth_below);
    });
    long nl = 0;
    if (opt.length_optimization && opt.move) nl += phase("smooth", [&] { return phases::length_round(eng, since.length, res.smooth, buf); });
    if (opt.sliver_below > 0 && opt.insert && opt.swap && opt.move)
      nl += phase("sliver", [&] { return phases::sliver_round(eng, opt.sliver_below, res.swap, res.smooth, res.collapse, buf); });
    log_line("polish %d: %7ld swaps %7ld moves %7ld slivers treated, %d cells", k + 1, nw, nm, nl, mesh.n_cells());
    if (nw == 0 && nm == 0 && nl == 0) break;
  }
  // Last, the worst elements: their vertices by compass search, then the swaps this unlocks.
  for (int k = 0; k < opt.finish_passes; ++k) {
    const long no =
        !opt.move ? 0 : phase("optimize", [&] { return phases::optimize_worst(eng, opt.finish_below, res.smooth, buf); });
    const long nw =
        !opt.swap ? 0 : phase("swap", [&] { return phases::swap_rounds(eng, since.swap, res.swap, 2, opt.polish_swap_below, buf); });
    if (no == 0 && nw == 0) break;
  }
  auto outcomes = [&](const char* name, const OpCounts& c) {
    log_line("%-9s applied %8ld  inverted %8ld  quality %8ld  length %8ld  boundary %8ld  topology %8ld", name, c.n[0],
             c.n[1], c.n[2], c.n[3], c.n[4], c.n[5]);
  };
  outcomes("split", res.split);
  outcomes("collapse", res.collapse);
  outcomes("swap", res.swap);
  outcomes("smooth", res.smooth);
  return res;
}

}  // namespace aniso
