#include "rw/core/multipole.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "fmm_direct.h"
#include "fmm_expansion.h"
#include "fmm_kernels.h"

namespace rw::core {
namespace fmm {

namespace {

// Multipole acceptance parameter: a source cell of radius R_s is far from a
// target cell of radius R_t at centre distance d if R_t + R_s < theta d. The
// expansion error then falls like theta^(p+1) per interaction. kTheta is
// the base value; ChooseMac may open it wider in exchange for an order.
constexpr double kTheta = 0.5;

// Leaves with fewer items than this (geometric mean of the source and target
// leaf sizes) get higher orders and the core line check (OrderFor,
// SetSegments).
constexpr double kSmallLeaf = 16.0;

// Margin of the chosen (theta, p) over WorstError.
constexpr double kMargin = 1.4;

// Highest order at which WorstError was checked against the tests with
// theta > 0.5.
constexpr int kMaxWideOrder = 8;

// Returns the worst relative L2 error expected at order p and acceptance
// parameter theta: the largest errors measured over every configuration of
// tests/core/multipole_test.cc (the segments cut at 0.25 leaf radii are the
// worst at theta = 0.5: 5.6e-4 at p = 4, 7.0e-5 at p = 6, i.e.
// 3.45e-2 x 0.356^p), times (theta / 0.5)^(1.1 (p + 1)): a per-interaction
// error ~ theta^(p + 1). Swept over theta = 0.55 .. 0.8 and p = 4 .. 14 (the
// order forced up from OrderFor's, leaves >= 16 items), the largest error
// measured was 0.5 .. 0.85 of this for p <= 9, but 0.9 .. 1.9 of it at
// p = 11 .. 14, where errors fall slower (hence kMaxWideOrder).
double WorstError(int p, double theta) {
  return 3.45e-2 * std::pow(0.356, p) * std::pow(theta / kTheta, 1.1 * (p + 1));
}

// Returns the expansion order for the requested relative L2 error at
// theta = kTheta. With theta = 0.5, the largest relative L2 errors measured
// over the test configurations (wake-like filaments with images, random
// segments, random particles N = 2e4 .. 1e5; tests/core/multipole_test.cc,
// BM_Particles) are 2.8e-4, 4.5e-5, 2.2e-6, 9.6e-7, 4.3e-7 and 1.9e-7 at
// p = 4, 6, 9, 10, 11, 12: err(p) ~ 1.09e-2 x 0.40^p. The order chosen keeps
// 1.5 err(p) below the request (a margin of 1.5 over the worst case seen):
// p = 4, 6, 11 for 1e-3, 1e-4, 1e-6.
//
// Those configurations use leaves of 16 .. 128 items. With smaller leaves
// more of the field comes through translations and their errors add up
// (measured on 600 random segments at 700 targets, 1e-4: 4.6e-5, 1.1e-4,
// 1.7e-4, 4.6e-4 at 16, 8, 3.9, 1 items per leaf, the geometric mean of the
// source and target leaf sizes), partly through the core factor near the
// segments' lines (hence the line check, SetSegments), partly through
// truncation: it grows about like (16 / leaf)^0.83 and an order gains a
// factor 2.5, so ceil(0.83 ln(16 / leaf) / ln 2.5) orders are added (then
// 3.9e-5 .. 2.1e-5 from 16 down to 1 item per leaf).
//
// The segments cut at 0.25 leaf radii (added to the tests later) err more
// at low orders (5.6e-4 at p = 4, 5.4e-3 at p = 2: over 3e-3 and 5e-4
// requests that this rule alone gives p = 2 and 4), so the order must also
// keep kMargin WorstError within the request; that keeps p = 4, 6, 11 at
// 1e-3, 1e-4, 1e-6 and raises it in between (3e-3: p = 3, 5e-4: p = 5).
int OrderFor(double eps, int source_leaf, int target_leaf) {
  int p = 2;
  while (p < kMaxOrder && (1.5 * 1.09e-2 * std::pow(0.40, p) > eps ||
                           kMargin * WorstError(p, kTheta) > eps)) {
    ++p;
  }
  const double leaf = std::sqrt(static_cast<double>(source_leaf) * target_leaf);
  if (leaf < kSmallLeaf) {
    p += static_cast<int>(std::ceil(0.83 * std::log(kSmallLeaf / leaf) / std::log(2.5)));
  }
  return std::min(p, kMaxOrder);
}

// The opening criterion and order chosen together.
struct Mac {
  double theta;  // Acceptance parameter (dimensionless).
  int order;     // Expansion order p.
};

// Returns the relative cost of a field evaluation at (theta, p): near pairs
// fall like theta^-2.3 and the far work (P2M, M2L, L2P per target) grows
// like terms(p)^1.3. Measured on BM_SeedCase (800 segments, 1e4 targets,
// leaves 16 / 128, one thread): at theta = 0.5 the near field takes 2.1 ms
// (3.3M pairs; 2.3M at 0.6, 1.5M at 0.7) and the far field 0.30, 0.55, 0.9,
// 1.45, 2.2 ms at p = 4 .. 8.
double MacCost(double theta, int p) {
  const double terms = (p + 1.0) * (p + 2.0) * (p + 3.0) / 6.0;
  return 2.1 * std::pow(theta / kTheta, -2.3) + 0.30 * std::pow(terms / 35.0, 1.3);
}

// Returns the opening criterion and order for the requested error: the
// order of OrderFor at theta = 0.5, or one order more with theta opened to
// 0.55 or 0.6 where kMargin WorstError stays within the request and the
// cost falls. The wider theta trades near pairs for an order: it pays
// where OrderFor's order has slack (1e-3: p = 5 at
// theta = 0.6 instead of p = 4 at 0.5, worst measured 5.0e-4, near pairs
// -30 %) and not at 1e-4 or 1e-6, where an order costs more than the near
// pairs it saves (BM_SeedCase at 1e-4: 3.0 ms at theta 0.5, p 6; 3.4 ms
// at 0.55, p 7; 3.9 ms at 0.6, p 8). Leaves below kSmallLeaf keep
// theta = 0.5: their field comes mostly through translations, whose cost
// this model does not describe (and 2 / 2 leaves at 0.6 reached 0.64 of
// 1e-3 with one order more).
Mac ChooseMac(double eps, int source_leaf, int target_leaf) {
  Mac best{kTheta, OrderFor(eps, source_leaf, target_leaf)};
  if (std::sqrt(static_cast<double>(source_leaf) * target_leaf) < kSmallLeaf) return best;
  const int p = best.order + 1;
  if (p > kMaxWideOrder) return best;
  double best_cost = MacCost(best.theta, best.order);
  for (double theta : {0.55, 0.6}) {
    const double cost = MacCost(theta, p);
    if (kMargin * WorstError(p, theta) <= eps && cost < best_cost) {
      best = {theta, p};
      best_cost = cost;
    }
  }
  return best;
}

// Returns k such that the core factor F of the model differs from 1 by less
// than eps at distances h >= k r_c from a vortex's axis.
double CoreDistanceFactor(CoreModel model, double eps) {
  switch (model) {
    case CoreModel::kVatistas2: return std::pow(2.0 * eps, -0.25);  // 1 - F ~ r_c^4 / (2 h^4).
    case CoreModel::kScully: return std::sqrt(1.0 / eps);           // 1 - F = r_c^2 / (r_c^2 + h^2).
    case CoreModel::kLambOseen: return std::sqrt(std::log(1.0 / eps) / kOseenAlpha);
    case CoreModel::kSingular: return 0.0;
  }
  return 0.0;
}

// Gauss-Legendre nodes (on [0, 1]) and weights (sum 1) of n points, exact
// for polynomials of degree 2 n - 1.
void GaussLegendre(int n, std::vector<double>* nodes, std::vector<double>* weights) {
  nodes->resize(n);
  weights->resize(n);
  for (int i = 0; i < n; ++i) {
    double x = std::cos(3.14159265358979323846 * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    (*nodes)[i] = 0.5 * (1.0 - x);
    (*weights)[i] = 1.0 / ((1.0 - x * x) * dp * dp);  // 2 / ((1 - x^2) P'^2), halved for [0, 1].
  }
}

struct Cell {
  double c[3];      // Centre (m).
  double r;         // Radius of a sphere about c holding all its items (m).
  double rc_max;    // Largest core radius of its segments (m).
  double lo[3], hi[3];  // Bounding box of its items' extents (m).
  int begin, end;   // Range of sorted items.
  int child[2];     // Children, -1 for a leaf.
};

// A kd-tree over items with a key point and an extent (two points whose
// segment contains the item).
struct Tree {
  std::vector<Cell> cells;
  std::vector<int> leaves;
  std::vector<int> perm;    // Sorted position -> item.
  std::vector<double> key;  // 3 per item (m).
  std::vector<double> ext;  // 6 per item: both extent points (m).
  std::vector<double> rc;   // Core radius per item (m), or empty.
  int leaf_size = 32;
  int split_align = 1;  // Split sizes rounded to a multiple of this (1: median).

  void Build(int n) {
    perm.resize(n);
    for (int i = 0; i < n; ++i) perm[i] = i;
    cells.clear();
    leaves.clear();
    cells.reserve(4 * (n / std::max(1, leaf_size)) + 8);
    if (n > 0) BuildRange(0, n);
  }

  int BuildRange(int b, int e) {
    const int id = static_cast<int>(cells.size());
    cells.emplace_back();
    Cell cell;
    cell.begin = b;
    cell.end = e;
    cell.child[0] = cell.child[1] = -1;
    if (e - b <= leaf_size) {
      // Leaf: exact bounding box of the extents, sphere about its centre.
      double lo[3], hi[3];
      for (int c = 0; c < 3; ++c) {
        lo[c] = std::numeric_limits<double>::infinity();
        hi[c] = -std::numeric_limits<double>::infinity();
      }
      double rc_max = 0.0;
      for (int q = b; q < e; ++q) {
        const int i = perm[q];
        for (int c = 0; c < 3; ++c) {
          lo[c] = std::min(lo[c], std::min(ext[6 * i + c], ext[6 * i + 3 + c]));
          hi[c] = std::max(hi[c], std::max(ext[6 * i + c], ext[6 * i + 3 + c]));
        }
        if (!rc.empty()) rc_max = std::max(rc_max, rc[i]);
      }
      for (int c = 0; c < 3; ++c) cell.c[c] = 0.5 * (lo[c] + hi[c]);
      double r2 = 0.0;
      for (int q = b; q < e; ++q) {
        const int i = perm[q];
        for (int end_point = 0; end_point < 2; ++end_point) {
          const double* x = &ext[6 * i + 3 * end_point];
          const double dx = x[0] - cell.c[0], dy = x[1] - cell.c[1], dz = x[2] - cell.c[2];
          r2 = std::max(r2, dx * dx + dy * dy + dz * dz);
        }
      }
      cell.r = std::sqrt(r2);
      cell.rc_max = rc_max;
      for (int c = 0; c < 3; ++c) {
        cell.lo[c] = lo[c];
        cell.hi[c] = hi[c];
      }
      cells[id] = cell;
      leaves.push_back(id);
      return id;
    }
    // Internal cell: split the keys at the median of their longest extent;
    // the geometry then follows from the children (one pass per level over
    // the keys only).
    double klo[3], khi[3];
    for (int c = 0; c < 3; ++c) {
      klo[c] = std::numeric_limits<double>::infinity();
      khi[c] = -std::numeric_limits<double>::infinity();
    }
    for (int q = b; q < e; ++q) {
      const double* k = &key[3 * perm[q]];
      for (int c = 0; c < 3; ++c) {
        klo[c] = std::min(klo[c], k[c]);
        khi[c] = std::max(khi[c], k[c]);
      }
    }
    int axis = 0;
    for (int c = 1; c < 3; ++c) {
      if (khi[c] - klo[c] > khi[axis] - klo[axis]) axis = c;
    }
    // The median, or with split_align the multiple of split_align nearest to
    // it (target trees: leaves then fill whole SIMD blocks of the near field).
    int half = (e - b) / 2;
    if (split_align > 1 && e - b >= 2 * split_align) {
      half = std::clamp((half + split_align / 2) / split_align * split_align, split_align,
                        e - b - split_align);
    }
    const int mid = b + half;
    const double* k = key.data();
    std::nth_element(perm.begin() + b, perm.begin() + mid, perm.begin() + e,
                     [k, axis](int x, int y) {
                       const double kx = k[3 * x + axis], ky = k[3 * y + axis];
                       return kx < ky || (kx == ky && x < y);
                     });
    cell.child[0] = BuildRange(b, mid);
    cell.child[1] = BuildRange(mid, e);
    const Cell& c0 = cells[cell.child[0]];
    const Cell& c1 = cells[cell.child[1]];
    for (int c = 0; c < 3; ++c) {
      cell.lo[c] = std::min(c0.lo[c], c1.lo[c]);
      cell.hi[c] = std::max(c0.hi[c], c1.hi[c]);
      cell.c[c] = 0.5 * (cell.lo[c] + cell.hi[c]);
    }
    // A sphere holding both children's spheres holds every item.
    double r = 0.0;
    for (const Cell* ch : {&c0, &c1}) {
      const double dx = ch->c[0] - cell.c[0], dy = ch->c[1] - cell.c[1], dz = ch->c[2] - cell.c[2];
      r = std::max(r, std::sqrt(dx * dx + dy * dy + dz * dz) + ch->r);
    }
    cell.r = r;
    cell.rc_max = std::max(c0.rc_max, c1.rc_max);
    cells[id] = cell;
    return id;
  }
};

// Compressed interaction lists: the sources of target cell t are
// src[off[t] .. off[t + 1]).
struct Lists {
  std::vector<int> off;
  std::vector<int> src;
  std::vector<int> pair_t, pair_s;  // Traversal output, in traversal order.

  void Clear() {
    pair_t.clear();
    pair_s.clear();
  }
  void Add(int t, int s) {
    pair_t.push_back(t);
    pair_s.push_back(s);
  }
  // Groups the pairs by target cell, keeping the traversal order within each
  // target (a counting sort: deterministic).
  void Compress(int target_cells) {
    // off[] counts, then prefix sums; cursor[] is each target's write position.
    off.assign(target_cells + 1, 0);
    for (int t : pair_t) ++off[t + 1];
    for (int t = 0; t < target_cells; ++t) off[t + 1] += off[t];
    src.resize(pair_s.size());
    cursor.assign(off.begin(), off.end() - 1);
    for (size_t q = 0; q < pair_t.size(); ++q) src[cursor[pair_t[q]]++] = pair_s[q];
  }
  std::vector<int> cursor;  // Scratch of Compress.
};

enum class Kind { kSegments, kParticles };

// Per-thread gathered near-field sources of one target leaf (grows only).
struct NearScratch {
  SegmentSoA<float> seg_f;
  SegmentSoA<double> seg_d;
  ParticleSoA<float> par_f;
  ParticleSoA<double> par_d;
  template <class T, bool kSegments>
  auto& Get() {
    if constexpr (kSegments && std::is_same_v<T, float>) return seg_f;
    else if constexpr (kSegments) return seg_d;
    else if constexpr (std::is_same_v<T, float>) return par_f;
    else return par_d;
  }
};

NearScratch& Near() {
  thread_local NearScratch scratch;
  return scratch;
}

}  // namespace

// The tree machinery shared by both evaluators: target tree (kept between
// calls), source tree and moments (rebuilt per call), dual-tree traversal
// into per-target-cell interaction lists, M2L per target cell and L2L, then
// per target leaf L2P plus the gathered, re-centred near field. Each phase
// runs fixed chunks through the ParallelFor and writes disjoint data.
class Engine {
 public:
  Engine(const MultipoleOptions& options, Kind kind)
      : options_(options),
        kind_(kind),
        mac_(options.order > 0 ? Mac{kTheta, options.order}
                               : ChooseMac(options.relative_error, options.source_leaf_size,
                                           options.target_leaf_size)),
        exp_(mac_.order) {
    single_ = options.relative_error >= 1e-5;
    small_leaves_ = std::sqrt(static_cast<double>(options.source_leaf_size) *
                              options.target_leaf_size) < kSmallLeaf;
    stats_.order = exp_.order();
    stats_.theta = mac_.theta;
    stats_.single_precision = single_;
    GaussLegendre(exp_.order() / 2 + 1, &gauss_t_, &gauss_w_);
    src_.leaf_size = options.source_leaf_size;
    tgt_.leaf_size = options.target_leaf_size;
    // Target leaves of whole float SIMD blocks (16 lanes) where they hold at
    // least two: a leaf of 37 targets would run 3 blocks of 16 (77 % used).
    if (options.target_leaf_size >= 32) tgt_.split_align = 16;
  }

  const MultipoleOptions& options() const { return options_; }
  const MultipoleStats& stats() const { return stats_; }
  MultipoleStats& mutable_stats() { return stats_; }
  bool single() const { return single_; }
  bool prepared() const { return prepared_; }
  int target_count() const { return m_; }
  // Returns the prepared targets in their original order, AoS (m).
  const double* target_points() const { return tpts_.data(); }

  bool UseDirect(double sources, double targets) const {
    return options_.auto_direct && sources * targets <= options_.direct_max_interactions;
  }

  void PrepareTargets(const Eigen::Ref<const Eigen::Matrix3Xd>& targets) {
    m_ = static_cast<int>(targets.cols());
    tpts_.resize(3 * m_);
    tgt_.key.resize(3 * m_);
    tgt_.ext.resize(6 * m_);
    tgt_.rc.clear();
    // A non-finite target is placed at the origin for the tree (it must not
    // break the sort) and keeps its coordinates, so only its own velocity
    // comes out NaN.
    stats_.nonfinite_targets = 0;
    for (int j = 0; j < m_; ++j) {
      const bool ok = std::isfinite(targets(0, j)) && std::isfinite(targets(1, j)) &&
                      std::isfinite(targets(2, j));
      stats_.nonfinite_targets += ok ? 0 : 1;
      for (int c = 0; c < 3; ++c) {
        const double x = targets(c, j);
        const double xt = ok ? x : 0.0;
        tpts_[3 * j + c] = x;
        tgt_.key[3 * j + c] = xt;
        tgt_.ext[6 * j + c] = xt;
        tgt_.ext[6 * j + 3 + c] = xt;
      }
    }
    tgt_.Build(m_);
    if (m_ > 0) {
      for (int c = 0; c < 3; ++c) origin_[c] = tgt_.cells[0].c[c];
    }
    // Sorted targets relative to the centre of their leaf, padded by one
    // SIMD width (the padding lanes are computed and discarded).
    const int padded = m_ + 16;
    tsorted_.resize(3 * m_);
    for (auto* v : {&tf_[0], &tf_[1], &tf_[2]}) v->assign(padded, 0.0f);
    for (auto* v : {&td_[0], &td_[1], &td_[2]}) v->assign(padded, 0.0);
    for (int leaf : tgt_.leaves) {
      const Cell& cell = tgt_.cells[leaf];
      for (int q = cell.begin; q < cell.end; ++q) {
        const int j = tgt_.perm[q];
        for (int c = 0; c < 3; ++c) {
          const double x = tpts_[3 * j + c];
          tsorted_[3 * q + c] = x;
          tf_[c][q] = static_cast<float>(x - cell.c[c]);
          td_[c][q] = x - cell.c[c];
        }
      }
    }
    local_.resize(tgt_.cells.size() * 3 * exp_.terms() + Expansion::kLanes);
    // Parents and the cells below the root by depth (for the L2L batches).
    const int tc = static_cast<int>(tgt_.cells.size());
    parent_.assign(tc, -1);
    depth_.assign(tc, 0);
    int max_depth = 0;
    for (int id = 0; id < tc; ++id) {  // pre-order: parents first
      const Cell& cell = tgt_.cells[id];
      for (int k = 0; k < 2 && cell.child[0] >= 0; ++k) {
        parent_[cell.child[k]] = id;
        depth_[cell.child[k]] = depth_[id] + 1;
        max_depth = std::max(max_depth, depth_[id] + 1);
      }
    }
    level_off_.assign(max_depth + 1, 0);  // level d (depth d + 1) starts at level_off_[d]
    for (int id = 1; id < tc; ++id) ++level_off_[depth_[id]];
    for (int d = 1; d <= max_depth; ++d) level_off_[d] += level_off_[d - 1];
    by_level_.resize(tc > 0 ? tc - 1 : 0);
    level_cursor_.assign(level_off_.begin(), level_off_.end() - 1);
    for (int id = 1; id < tc; ++id) by_level_[level_cursor_[depth_[id] - 1]++] = id;
    // The cut length follows the size of the target leaves: segments much
    // longer than a leaf make source cells that no leaf can accept as far.
    piece_length_ = 0.0;
    if (options_.piece_length_leaf_radii > 0.0 && !tgt_.leaves.empty()) {
      leaf_radii_.resize(tgt_.leaves.size());
      for (size_t q = 0; q < tgt_.leaves.size(); ++q) leaf_radii_[q] = tgt_.cells[tgt_.leaves[q]].r;
      const auto mid = leaf_radii_.begin() + static_cast<long>(leaf_radii_.size() / 2);
      std::nth_element(leaf_radii_.begin(), mid, leaf_radii_.end());
      piece_length_ = options_.piece_length_leaf_radii * *mid;
    }
    prepared_ = true;
    stats_.target_cells = static_cast<int>(tgt_.cells.size());
  }

  // Returns input, or its segments cut into equal pieces no longer than
  // piece_length_ (options_.piece_length_leaf_radii median target-leaf
  // radii; at most kMaxPieces per segment). The pieces of a segment lie on
  // its line, so their kernels (the core factor depends on the distance h to
  // that line) add up to the segment's: the cut changes only rounding, while
  // the short pieces make compact source cells that the far field accepts.
  const SegmentSet& Split(const SegmentSet& input) {
    const double lmax = piece_length_;
    stats_.piece_length_m = 0.0;
    if (!(lmax > 0.0)) return input;
    auto pieces_of = [lmax](const SegmentSet& s, int i) {
      const double len = (s.b.col(i) - s.a.col(i)).norm();
      if (!std::isfinite(len) || len <= lmax) return 1;
      return static_cast<int>(std::min(std::ceil(len / lmax), static_cast<double>(kMaxPieces)));
    };
    int total = 0;
    for (int i = 0; i < input.size(); ++i) total += pieces_of(input, i);
    if (total == input.size()) return input;
    stats_.piece_length_m = lmax;
    pieces_.Reserve(total);
    for (int i = 0; i < input.size(); ++i) {
      const int k = pieces_of(input, i);
      const Eigen::Vector3d a = input.a.col(i), b = input.b.col(i), l = b - a;
      // Piece j runs from node j to node j + 1; the end nodes are the
      // segment's own (no rounding at the junctions with its neighbours).
      auto node = [&](int j) -> Eigen::Vector3d {
        if (j == 0) return a;
        if (j == k) return b;
        return a + l * (static_cast<double>(j) / k);
      };
      for (int j = 0; j < k; ++j) {
        pieces_.Push(node(j), node(j + 1), input.gamma[i], input.core_radius[i]);
      }
    }
    return pieces_;
  }

  // Builds the source tree of segments (cut into pieces first if asked).
  void SetSegments(const SegmentSet& input, CoreModel model) {
    model_ = model;
    const SegmentSet& s = Split(input);
    // Non-finite segments (a blown-up wake) are left out and counted; they
    // would otherwise poison the tree and every velocity.
    valid_.resize(s.size());
    int n = 0;
    for (int i = 0; i < s.size(); ++i) {
      bool ok = std::isfinite(s.gamma[i]) && std::isfinite(s.core_radius[i]) &&
                s.core_radius[i] >= 0.0;
      for (int c = 0; c < 3; ++c) ok = ok && std::isfinite(s.a(c, i)) && std::isfinite(s.b(c, i));
      if (ok) valid_[n++] = i;
    }
    stats_.nonfinite_sources = s.size() - n;
    stats_.tree_sources = n;
    n_ = n;
    src_.key.resize(3 * n);
    src_.ext.resize(6 * n);
    src_.rc.resize(n);
    for (int k = 0; k < n; ++k) {
      const int i = valid_[k];
      for (int c = 0; c < 3; ++c) {
        src_.key[3 * k + c] = 0.5 * (s.a(c, i) + s.b(c, i));
        src_.ext[6 * k + c] = s.a(c, i);
        src_.ext[6 * k + 3 + c] = s.b(c, i);
      }
      src_.rc[k] = s.core_radius[i];
    }
    src_.Build(n);
    seg_d_.Resize(n);
    for (int q = 0; q < n; ++q) seg_d_.Set(q, s, valid_[src_.perm[q]], model, origin_);
    segments_ = &s;
    core_factor_ = CoreDistanceFactor(model, options_.relative_error);
    // A far segment's expansion drops its core factor, which is exact only
    // away from the segment's whole line (the kernel's h is the distance to
    // the infinite line): near the line's extension F < 1 changes the
    // contribution by up to ~0.35 r_c / d of it. Below 5e-5 that matters, so
    // every segment's line is checked against the target cell (segments cut
    // at 0.25 leaf radii at 1e-5: 1.0e-5 without the check, 3.7e-6 with it;
    // errors within the request without it from 5e-5 up: 2.6e-5 at 5e-5,
    // where the check would double the near pairs), and with
    // small leaves at any request (many more far pairs: 600 random segments
    // at 1e-4 with one item per leaf, 3.6e-4 without the check, 2.1e-5 with
    // it and the orders OrderFor adds).
    line_check_ = model != CoreModel::kSingular && (options_.relative_error < 5e-5 || small_leaves_);
  }

  // Builds the source tree and the moments of particles.
  void SetParticles(const Eigen::Ref<const Eigen::Matrix3Xd>& pos,
                    const Eigen::Ref<const Eigen::Matrix3Xd>& str) {
    valid_.resize(pos.cols());
    int n = 0;
    for (int i = 0; i < pos.cols(); ++i) {
      bool ok = true;
      for (int c = 0; c < 3; ++c) ok = ok && std::isfinite(pos(c, i)) && std::isfinite(str(c, i));
      if (ok) valid_[n++] = i;
    }
    stats_.nonfinite_sources = static_cast<int>(pos.cols()) - n;
    stats_.tree_sources = n;
    stats_.piece_length_m = 0.0;
    n_ = n;
    src_.key.resize(3 * n);
    src_.ext.resize(6 * n);
    src_.rc.clear();
    pstr_.resize(3 * n);
    for (int k = 0; k < n; ++k) {
      const int i = valid_[k];
      for (int c = 0; c < 3; ++c) {
        src_.key[3 * k + c] = pos(c, i);
        src_.ext[6 * k + c] = pos(c, i);
        src_.ext[6 * k + 3 + c] = pos(c, i);
        pstr_[3 * k + c] = str(c, i) * kInv4Pi;
      }
    }
    src_.Build(n);
    par_d_.Resize(n);
    for (int q = 0; q < n; ++q) {
      const int k = src_.perm[q];
      const int i = valid_[k];
      par_d_.x[q] = pos(0, i) - origin_[0];
      par_d_.y[q] = pos(1, i) - origin_[1];
      par_d_.z[q] = pos(2, i) - origin_[2];
      par_d_.qx[q] = pstr_[3 * k];
      par_d_.qy[q] = pstr_[3 * k + 1];
      par_d_.qz[q] = pstr_[3 * k + 2];
    }
    segments_ = nullptr;
    core_factor_ = 0.0;
    line_check_ = false;
  }

  // Runs traversal, translations and the leaf phase; writes out (AoS, m/s)
  // for the prepared targets in their original order.
  void Run(double* out) {
    stats_.used_direct = false;
    stats_.source_cells = static_cast<int>(src_.cells.size());
    if (m_ == 0) return;
    if (n_ == 0) {
      std::fill(out, out + 3 * m_, 0.0);
      return;
    }
    m2l_.Clear();
    p2p_.Clear();
    Traverse(0, 0);
    const int tc = static_cast<int>(tgt_.cells.size());
    m2l_.Compress(tc);
    p2p_.Compress(tc);
    // The traversal needs only the cells' geometry: the moments follow, for
    // the cells that some M2L reads (and their subtrees) only.
    Upward();
    stats_.m2l = static_cast<long long>(m2l_.src.size());
    long long near = 0;
    for (size_t q = 0; q < p2p_.pair_t.size(); ++q) {
      const Cell& a = tgt_.cells[p2p_.pair_t[q]];
      const Cell& b = src_.cells[p2p_.pair_s[q]];
      near += static_cast<long long>(a.end - a.begin) * (b.end - b.begin);
    }
    stats_.near_interactions = near;
    Downward();
    LeafPhase(out);
  }

 private:
  static constexpr int kCellChunk = 8;
  static constexpr int kMaxPieces = 64;  // Most pieces a segment is cut into.
  static constexpr int kLeafChunk = 2;
  static constexpr int kM2LChunk = 32;  // Target cells per M2L chunk.

  double* M(int cell) { return &multipole_[static_cast<size_t>(cell) * 3 * exp_.terms()]; }
  double* L(int cell) { return &local_[static_cast<size_t>(cell) * 3 * exp_.terms()]; }

  // Computes the multipole moments of the source cells that the M2L lists
  // read, and of the cells below them (the M2M inputs); the other cells'
  // moments are never read and are left stale.
  void Upward() {
    const int nt = 3 * exp_.terms();
    const int sc = static_cast<int>(src_.cells.size());
    // M2LLanes reads up to 7 doubles past a cell's moments.
    multipole_.resize(static_cast<size_t>(sc) * nt + Expansion::kLanes);
    need_.assign(sc, 0);
    for (int s : m2l_.src) need_[s] = 1;
    // Cell ids are in pre-order (a parent before its children).
    for (int id = 0; id < sc; ++id) {
      const Cell& cell = src_.cells[id];
      if (need_[id] && cell.child[0] >= 0) need_[cell.child[0]] = need_[cell.child[1]] = 1;
    }
    needed_leaves_.clear();
    for (int leaf : src_.leaves) {
      if (need_[leaf]) needed_leaves_.push_back(leaf);
    }
    // No zero fill: P2M writes the leaves' moments, M2M the other cells'.
    const int leaves = static_cast<int>(needed_leaves_.size());
    const int chunks = (leaves + kCellChunk - 1) / kCellChunk;
    Engine* self = this;
    auto body = [self](int chunk) {
      const int lb = chunk * kCellChunk;
      const int le = std::min(static_cast<int>(self->needed_leaves_.size()), lb + kCellChunk);
      for (int q = lb; q < le; ++q) self->P2M(self->needed_leaves_[q]);
    };
    if (chunks <= 1) {
      for (int c = 0; c < chunks; ++c) body(c);
    } else {
      options_.parallel_for(chunks, body);
    }
    // M2M level by level from the deepest (a cell's moments are complete
    // before its parent reads them), kLanes children at a time: the cells
    // below the root by decreasing depth, then by parent (a counting sort;
    // both children of a parent adjacent, summed before they are added).
    src_depth_.assign(sc, 0);
    src_parent_.assign(sc, -1);
    int max_depth = 0;
    for (int id = 0; id < sc; ++id) {  // pre-order: parents first
      const Cell& cell = src_.cells[id];
      if (cell.child[0] < 0) continue;
      for (int k = 0; k < 2; ++k) {
        src_depth_[cell.child[k]] = src_depth_[id] + 1;
        src_parent_[cell.child[k]] = id;
      }
      max_depth = std::max(max_depth, src_depth_[id] + 1);
    }
    src_level_off_.assign(max_depth + 2, 0);
    for (int id = 1; id < sc; ++id) ++src_level_off_[max_depth - src_depth_[id] + 1];
    for (int d = 1; d <= max_depth + 1; ++d) src_level_off_[d] += src_level_off_[d - 1];
    src_by_level_.resize(sc > 0 ? sc - 1 : 0);
    for (int id = 0; id < sc; ++id) {
      const Cell& cell = src_.cells[id];
      if (cell.child[0] < 0) continue;
      for (int k = 0; k < 2; ++k) {
        const int ch = cell.child[k];
        src_by_level_[src_level_off_[max_depth - src_depth_[ch]]++] = ch;
      }
    }
    // src_level_off_[d] now ends level d (depth max_depth - d); level d
    // starts where level d - 1 ends.
    constexpr int kL = Expansion::kLanes;
    for (int level = 0; level < max_depth; ++level) {
      int q = level == 0 ? 0 : src_level_off_[level - 1];
      const int qe = src_level_off_[level];
      while (q < qe) {
        const double* children[kL];
        double* parents[kL];
        double s[3][kL];
        int count = 0;
        for (; q < qe && count < kL; ++q) {
          const int id = src_by_level_[q];
          const int up = src_parent_[id];
          if (!need_[up]) continue;
          const Cell& ch = src_.cells[id];
          const Cell& pa = src_.cells[up];
          children[count] = M(id);
          parents[count] = M(up);
          for (int c = 0; c < 3; ++c) s[c][count] = ch.c[c] - pa.c[c];
          ++count;
        }
        // Siblings are adjacent and skipped together, so a block holds both
        // children of each of its parents (M2MBlock writes the parents).
        assert(count % 2 == 0);
        if (count > 0) exp_.M2MBlock(children, s, count, parents);
      }
    }
  }

  void P2M(int id) {
    constexpr int W = Expansion::kLanes;
    const Cell& cell = src_.cells[id];
    double* m = M(id);
    // Lane-wise accumulator for the whole leaf, reduced once at the end.
    thread_local std::vector<double> acc_buffer;
    const size_t acc_size = static_cast<size_t>(3) * exp_.terms() * W;
    if (acc_buffer.size() < acc_size) acc_buffer.resize(acc_size);
    double* acc = acc_buffer.data();
    double d[3][W], alpha[3][W];
    int lane = 0;
    bool first = true;  // the first block writes acc (a leaf has >= 1 item)
    auto flush = [&] {
      for (int k = lane; k < W; ++k) {
        for (int c = 0; c < 3; ++c) d[c][k] = alpha[c][k] = 0.0;
      }
      exp_.P2MBlock(d, alpha, acc, first);
      first = false;
      lane = 0;
    };
    for (int q = cell.begin; q < cell.end; ++q) {
      const int i = src_.perm[q];
      if (kind_ == Kind::kParticles) {
        for (int c = 0; c < 3; ++c) {
          d[c][lane] = src_.key[3 * i + c] - cell.c[c];
          alpha[c][lane] = pstr_[3 * i + c];
        }
        if (++lane == W) flush();
      } else {
        const double* a = &src_.ext[6 * i];
        const double* b = &src_.ext[6 * i + 3];
        const double l[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        const double g = segments_->gamma[valid_[i]] * kInv4Pi;
        for (size_t k = 0; k < gauss_t_.size(); ++k) {
          const double t = gauss_t_[k], w = g * gauss_w_[k];
          for (int c = 0; c < 3; ++c) {
            d[c][lane] = a[c] + t * l[c] - cell.c[c];
            alpha[c][lane] = w * l[c];
          }
          if (++lane == W) flush();
        }
      }
    }
    if (lane > 0) flush();
    exp_.P2MFinish(acc, m);
  }

  void Traverse(int t, int s) {
    const Cell& a = tgt_.cells[t];
    const Cell& b = src_.cells[s];
    const double dx = a.c[0] - b.c[0], dy = a.c[1] - b.c[1], dz = a.c[2] - b.c[2];
    const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (a.r + b.r < mac_.theta * d && d - a.r - b.r >= core_factor_ * b.rc_max &&
        (!line_check_ || LinesClear(a, b))) {
      m2l_.Add(t, s);
      return;
    }
    const bool t_leaf = a.child[0] < 0, s_leaf = b.child[0] < 0;
    if (t_leaf && s_leaf) {
      p2p_.Add(t, s);
      return;
    }
    if (s_leaf || (!t_leaf && a.r >= b.r)) {
      const int c0 = a.child[0], c1 = a.child[1];
      Traverse(c0, s);
      Traverse(c1, s);
    } else {
      const int c0 = b.child[0], c1 = b.child[1];
      Traverse(t, c0);
      Traverse(t, c1);
    }
  }

  // Returns true if the target cell a lies outside the core-influence
  // cylinder (core_factor_ r_c) about the line of every segment of cell b.
  bool LinesClear(const Cell& a, const Cell& b) const {
    const double cx = a.c[0] - origin_[0], cy = a.c[1] - origin_[1], cz = a.c[2] - origin_[2];
    for (int q = b.begin; q < b.end; ++q) {
      const double r1x = cx - seg_d_.ax[q], r1y = cy - seg_d_.ay[q], r1z = cz - seg_d_.az[q];
      const double lx = seg_d_.lx[q], ly = seg_d_.ly[q], lz = seg_d_.lz[q];
      const double ux = ly * r1z - lz * r1y, uy = lz * r1x - lx * r1z, uz = lx * r1y - ly * r1x;
      const double h = std::sqrt((ux * ux + uy * uy + uz * uz) * seg_d_.inv_l2[q]);
      if (h - a.r < core_factor_ * src_.rc[src_.perm[q]]) return false;
    }
    return true;
  }

  void Downward() {
    const int nt = 3 * exp_.terms();
    const int tc = static_cast<int>(tgt_.cells.size());
    // L2LBlock reads up to 7 doubles past a cell's local.
    local_.resize(static_cast<size_t>(tc) * nt + Expansion::kLanes);
    has_local_.assign(tc, 0);
    for (int t = 0; t < tc; ++t) has_local_[t] = m2l_.off[t + 1] > m2l_.off[t] ? 1 : 0;
    // Chunks of kM2LChunk target cells; a chunk's pairs (its cells' lists,
    // concatenated) fill the lanes of the M2L blocks whatever their target
    // cell, and each lane's expansion is added to its target's local after
    // the block (adjacent lanes of one target summed first). The order of
    // every addition depends only on the lists.
    const int chunks = (tc + kM2LChunk - 1) / kM2LChunk;
    Engine* self = this;
    auto body = [self](int chunk) {
      const int nterm = 3 * self->exp_.terms();
      const int p = self->exp_.order();
      const int cb = chunk * kM2LChunk;
      const int ce = std::min(static_cast<int>(self->tgt_.cells.size()), cb + kM2LChunk);
      // Only cells with a list start from zero; the others are written by
      // their L2L (or never read: has_local_).
      for (int t = cb; t < ce; ++t) {
        if (self->has_local_[t]) std::fill(self->L(t), self->L(t) + nterm, 0.0);
      }
      const int lb = self->m2l_.off[cb], le = self->m2l_.off[ce];
      if (lb == le) return;
      constexpr int kL = Expansion::kLanes;
      // Lane-wise expansions of one block (+ the rows M2LScatter overreads).
      thread_local std::vector<double> acc_buffer;
      const size_t acc_size = static_cast<size_t>(nterm + kL) * kL;
      if (acc_buffer.size() < acc_size) acc_buffer.resize(acc_size);
      double* acc = acc_buffer.data();
      int t = cb;
      for (int q0 = lb; q0 < le; q0 += kL) {
        const int count = std::min(kL, le - q0);
        const double* moments[kL];
        double* locals[kL];
        double r[3][kL];
        for (int k = 0; k < count; ++k) {
          const int q = q0 + k;
          while (self->m2l_.off[t + 1] <= q) ++t;
          const int s = self->m2l_.src[q];
          const Cell& a = self->tgt_.cells[t];
          const Cell& b = self->src_.cells[s];
          moments[k] = self->M(s);
          locals[k] = self->L(t);
          for (int c = 0; c < 3; ++c) r[c][k] = a.c[c] - b.c[c];
        }
        self->exp_.M2LLanes(moments, r, count, p, acc);
        self->exp_.M2LScatter(acc, count, p, locals);
      }
    };
    if (chunks <= 1) {
      for (int c = 0; c < chunks; ++c) body(c);
    } else {
      options_.parallel_for(chunks, body);
    }
    // L2L level by level (a parent's local is complete before its children
    // read it), kLanes children at a time, in the fixed level order.
    constexpr int kL = Expansion::kLanes;
    for (size_t level = 0; level + 1 < level_off_.size(); ++level) {
      int q = level_off_[level];
      const int qe = level_off_[level + 1];
      while (q < qe) {
        const double* parents[kL];
        double* children[kL];
        double t[3][kL];
        char overwrite[kL];
        int count = 0;
        for (; q < qe && count < kL; ++q) {
          const int id = by_level_[q];
          const int up = parent_[id];
          if (!has_local_[up]) continue;
          overwrite[count] = has_local_[id] ? 0 : 1;  // no M2L list: L2L writes it
          has_local_[id] = 1;
          const Cell& ch = tgt_.cells[id];
          const Cell& pa = tgt_.cells[up];
          parents[count] = L(up);
          children[count] = L(id);
          for (int c = 0; c < 3; ++c) t[c][count] = ch.c[c] - pa.c[c];
          ++count;
        }
        if (count > 0) exp_.L2LBlock(parents, t, count, children, overwrite);
      }
    }
  }

  template <class T, bool kSegments, CoreModel kModel>
  void Leaf(int id, double* out) {
    using S = Simd<T>;
    constexpr int kW = S::kWidth;
    const Cell& a = tgt_.cells[id];
    const double* l = L(id);
    constexpr int kL = Expansion::kLanes;
    if (!has_local_[id]) {
      // No far field reaches this leaf: the near field is the whole sum.
      for (int q = a.begin; q < a.end; ++q) {
        const int j = tgt_.perm[q];
        out[3 * j] = out[3 * j + 1] = out[3 * j + 2] = 0.0;
      }
    }
    for (int q0 = a.begin; q0 < a.end && has_local_[id]; q0 += kL) {
      const int n = std::min(kL, a.end - q0);
      double e[3][kL], u[3][kL];
      for (int k = 0; k < kL; ++k) {
        const int q = q0 + std::min(k, n - 1);
        for (int c = 0; c < 3; ++c) e[c][k] = tsorted_[3 * q + c] - a.c[c];
      }
      exp_.L2PBlock(l, e, u);
      for (int k = 0; k < n; ++k) {
        const int j = tgt_.perm[q0 + k];
        out[3 * j] = u[0][k];
        out[3 * j + 1] = u[1][k];
        out[3 * j + 2] = u[2][k];
      }
    }
    const int lb = p2p_.off[id], le = p2p_.off[id + 1];
    if (lb == le) return;
    // Gather the near sources, re-centred on this leaf, into one SoA.
    NearScratch& scratch = Near();
    const double shift[3] = {origin_[0] - a.c[0], origin_[1] - a.c[1], origin_[2] - a.c[2]};
    int count = 0;
    for (int q = lb; q < le; ++q) {
      const Cell& sc = src_.cells[p2p_.src[q]];
      count += sc.end - sc.begin;
    }
    const std::vector<T>* tp;
    if constexpr (std::is_same_v<T, float>) {
      tp = tf_;
    } else {
      tp = td_;
    }
    // Sized for all n_ sources (a leaf's near list holds each source at
    // most once), so that the buffers stop growing after the first call.
    auto& near = scratch.Get<T, kSegments>();
    near.Resize(std::max(count, n_));
    near.size = count;
    int at = 0;
    for (int q = lb; q < le; ++q) {
      const Cell& sc = src_.cells[p2p_.src[q]];
      if constexpr (kSegments) {
        CopyShifted(seg_d_, sc.begin, sc.end, shift, &near, at);
      } else {
        CopyShifted(par_d_, sc.begin, sc.end, shift, &near, at);
      }
      at += sc.end - sc.begin;
    }
    for (int b = a.begin; b < a.end; b += kW) {
      const auto px = S::Load(tp[0].data() + b);
      const auto py = S::Load(tp[1].data() + b);
      const auto pz = S::Load(tp[2].data() + b);
      auto ux = S::Zero(), uy = S::Zero(), uz = S::Zero();
      if constexpr (kSegments) {
        SegmentKernel<T, kModel>(near, 0, count, px, py, pz, ux, uy, uz);
      } else {
        ParticleKernel<T>(near, 0, count, px, py, pz, ux, uy, uz);
      }
      alignas(64) T rx[kW], ry[kW], rz[kW];
      S::Store(rx, ux);
      S::Store(ry, uy);
      S::Store(rz, uz);
      const int n = std::min(kW, a.end - b);
      for (int k = 0; k < n; ++k) {
        const int j = tgt_.perm[b + k];
        out[3 * j] += static_cast<double>(rx[k]);
        out[3 * j + 1] += static_cast<double>(ry[k]);
        out[3 * j + 2] += static_cast<double>(rz[k]);
      }
    }
  }

  template <class T, bool kSegments, CoreModel kModel>
  void LeafRange(int chunk, double* out) {
    const int lb = chunk * kLeafChunk;
    const int le = std::min(static_cast<int>(tgt_.leaves.size()), lb + kLeafChunk);
    for (int q = lb; q < le; ++q) Leaf<T, kSegments, kModel>(tgt_.leaves[q], out);
  }

  template <class T>
  void LeafDispatch(int chunk, double* out) {
    if (kind_ == Kind::kParticles) {
      LeafRange<T, false, CoreModel::kSingular>(chunk, out);
      return;
    }
    switch (model_) {
      case CoreModel::kVatistas2: LeafRange<T, true, CoreModel::kVatistas2>(chunk, out); break;
      case CoreModel::kScully: LeafRange<T, true, CoreModel::kScully>(chunk, out); break;
      case CoreModel::kLambOseen: LeafRange<T, true, CoreModel::kLambOseen>(chunk, out); break;
      case CoreModel::kSingular: LeafRange<T, true, CoreModel::kSingular>(chunk, out); break;
    }
  }

  void LeafPhase(double* out) {
    const int leaves = static_cast<int>(tgt_.leaves.size());
    const int chunks = (leaves + kLeafChunk - 1) / kLeafChunk;
    struct Ctx {
      Engine* self;
      double* out;
    } ctx{this, out};
    const Ctx* c = &ctx;
    auto body = [c](int chunk) {
      if (c->self->single_) {
        c->self->LeafDispatch<float>(chunk, c->out);
      } else {
        c->self->LeafDispatch<double>(chunk, c->out);
      }
    };
    if (chunks <= 1) {
      for (int k = 0; k < chunks; ++k) body(k);
    } else {
      options_.parallel_for(chunks, body);
    }
  }

  MultipoleOptions options_;
  Kind kind_;
  Mac mac_;  // Opening criterion and order in use.
  Expansion exp_;
  bool single_ = true;
  MultipoleStats stats_;
  std::vector<double> gauss_t_, gauss_w_;
  CoreModel model_ = CoreModel::kVatistas2;
  double core_factor_ = 0.0;
  bool line_check_ = false;
  bool small_leaves_ = false;  // Leaves below kSmallLeaf items (geometric mean).
  const SegmentSet* segments_ = nullptr;

  bool prepared_ = false;
  int m_ = 0;
  int n_ = 0;
  double origin_[3] = {0.0, 0.0, 0.0};
  std::vector<double> tpts_;     // Targets in the original order, AoS (m).
  std::vector<double> tsorted_;  // Targets in tree order, AoS (m).
  std::vector<float> tf_[3];     // Targets in tree order relative to their leaf centre, padded.
  std::vector<double> td_[3];
  Tree tgt_, src_;
  std::vector<double> pstr_;     // Particle strengths / (4 pi), per tree item.
  std::vector<int> valid_;       // Tree item -> index of a finite source.
  SegmentSoA<double> seg_d_;    // Sources in tree order relative to origin_.
  ParticleSoA<double> par_d_;
  std::vector<double> multipole_, local_;
  SegmentSet pieces_;               // Cut segments (piece_length_ > 0).
  double piece_length_ = 0.0;       // Longest uncut segment (m), 0: no cut.
  std::vector<double> leaf_radii_;  // Scratch of PrepareTargets.
  std::vector<char> need_;          // Source cell whose moments some M2L reads.
  std::vector<int> needed_leaves_;  // The source leaves among them.
  std::vector<char> has_local_;     // Target cell with a nonzero local expansion.
  std::vector<int> src_parent_;     // Source cell -> its parent (-1: root).
  std::vector<int> src_depth_;      // Source cell -> depth (root 0).
  std::vector<int> src_by_level_;   // Source cells below the root, deepest first.
  std::vector<int> src_level_off_;  // Ends of the levels in src_by_level_.
  std::vector<int> parent_;         // Target cell -> its parent (-1: root).
  std::vector<int> depth_;          // Target cell -> depth (root 0).
  std::vector<int> by_level_;       // Target cells below the root, by depth, then id.
  std::vector<int> level_off_;      // Depth d + 1 starts at by_level_[level_off_[d]].
  std::vector<int> level_cursor_;   // Scratch of PrepareTargets.
  Lists m2l_, p2p_;
};

}  // namespace fmm

std::string ValidateMultipoleOptions(const MultipoleOptions& o) {
  std::ostringstream err;
  if (!(o.relative_error >= 1e-8 && o.relative_error <= 1e-1)) {
    err << "multipole relative_error " << o.relative_error << " is outside [1e-8, 1e-1]";
  } else if (o.order < 0 || o.order > fmm::kMaxOrder) {
    err << "multipole order " << o.order << " is outside [0, " << fmm::kMaxOrder << "]";
  } else if (o.source_leaf_size < 1) {
    err << "multipole source_leaf_size " << o.source_leaf_size << " must be >= 1";
  } else if (o.target_leaf_size < 1) {
    err << "multipole target_leaf_size " << o.target_leaf_size << " must be >= 1";
  } else if (!(o.piece_length_leaf_radii >= 0.0 && std::isfinite(o.piece_length_leaf_radii))) {
    err << "multipole piece_length_leaf_radii " << o.piece_length_leaf_radii
        << " must be finite and >= 0";
  } else if (!(o.direct_max_interactions >= 0.0)) {
    err << "multipole direct_max_interactions " << o.direct_max_interactions << " must be >= 0";
  } else if (!o.parallel_for) {
    err << "multipole parallel_for is empty";
  }
  return err.str();
}

std::unique_ptr<MultipoleEvaluator> MultipoleEvaluator::Create(const MultipoleOptions& options,
                                                               std::string* error) {
  const std::string msg = ValidateMultipoleOptions(options);
  if (!msg.empty()) {
    if (error != nullptr) *error = msg;
    return nullptr;
  }
  return std::make_unique<MultipoleEvaluator>(options);
}

MultipoleEvaluator::MultipoleEvaluator(const MultipoleOptions& options)
    : engine_(std::make_unique<fmm::Engine>(options, fmm::Kind::kSegments)) {
  assert(ValidateMultipoleOptions(options).empty());
}

MultipoleEvaluator::~MultipoleEvaluator() = default;

void MultipoleEvaluator::Evaluate(const SegmentSet& sources, CoreModel model,
                                  const Eigen::Ref<const Eigen::Matrix3Xd>& targets,
                                  Eigen::Ref<Eigen::Matrix3Xd> velocities) {
  assert(velocities.cols() == targets.cols());
  // The direct path reads the columns as packed xyz triples.
  assert(targets.outerStride() == 3 && velocities.outerStride() == 3);
  fmm::Engine& e = *engine_;
  if (e.UseDirect(sources.size(), static_cast<double>(targets.cols()))) {
    velocities.setZero();
    fmm::DirectSegments(sources, model, targets.data(), static_cast<int>(targets.cols()),
                        velocities.data(), e.single(), e.options().parallel_for);
    e.mutable_stats().used_direct = true;
    e.mutable_stats().tree_sources = 0;
    e.mutable_stats().piece_length_m = 0.0;
    return;
  }
  e.PrepareTargets(targets);
  e.SetSegments(sources, model);
  e.Run(velocities.data());
}

void MultipoleEvaluator::PrepareTargets(const Eigen::Ref<const Eigen::Matrix3Xd>& targets) {
  engine_->PrepareTargets(targets);
}

void MultipoleEvaluator::EvaluatePrepared(const SegmentSet& sources, CoreModel model,
                                          Eigen::Ref<Eigen::Matrix3Xd> velocities) {
  fmm::Engine& e = *engine_;
  assert(e.prepared() && velocities.cols() == e.target_count());
  assert(velocities.outerStride() == 3);
  // With the target tree already built the tree pays from a quarter of the
  // crossover on (measured: 3.5 ms tree vs 4.0 ms direct at 800 x 1e4).
  if (e.UseDirect(4.0 * sources.size(), static_cast<double>(e.target_count()))) {
    velocities.setZero();
    fmm::DirectSegments(sources, model, e.target_points(), e.target_count(), velocities.data(),
                        e.single(), e.options().parallel_for);
    e.mutable_stats().used_direct = true;
    e.mutable_stats().tree_sources = 0;
    e.mutable_stats().piece_length_m = 0.0;
    return;
  }
  e.SetSegments(sources, model);
  e.Run(velocities.data());
}

const MultipoleStats& MultipoleEvaluator::stats() const { return engine_->stats(); }
const MultipoleOptions& MultipoleEvaluator::options() const { return engine_->options(); }

std::unique_ptr<ParticleMultipoleEvaluator> ParticleMultipoleEvaluator::Create(
    const MultipoleOptions& options, std::string* error) {
  const std::string msg = ValidateMultipoleOptions(options);
  if (!msg.empty()) {
    if (error != nullptr) *error = msg;
    return nullptr;
  }
  return std::make_unique<ParticleMultipoleEvaluator>(options);
}

ParticleMultipoleEvaluator::ParticleMultipoleEvaluator(const MultipoleOptions& options)
    : engine_(std::make_unique<fmm::Engine>(options, fmm::Kind::kParticles)) {
  assert(ValidateMultipoleOptions(options).empty());
}

ParticleMultipoleEvaluator::~ParticleMultipoleEvaluator() = default;

void ParticleMultipoleEvaluator::Evaluate(const Eigen::Ref<const Eigen::Matrix3Xd>& positions,
                                          const Eigen::Ref<const Eigen::Matrix3Xd>& strengths,
                                          const Eigen::Ref<const Eigen::Matrix3Xd>& targets,
                                          Eigen::Ref<Eigen::Matrix3Xd> velocities) {
  assert(positions.cols() == strengths.cols() && velocities.cols() == targets.cols());
  assert(targets.outerStride() == 3 && velocities.outerStride() == 3);
  fmm::Engine& e = *engine_;
  if (e.UseDirect(static_cast<double>(positions.cols()), static_cast<double>(targets.cols()))) {
    velocities.setZero();
    fmm::DirectParticles(positions, strengths, targets.data(), static_cast<int>(targets.cols()),
                         velocities.data(), e.single(), e.options().parallel_for);
    e.mutable_stats().used_direct = true;
    e.mutable_stats().tree_sources = 0;
    e.mutable_stats().piece_length_m = 0.0;
    return;
  }
  e.PrepareTargets(targets);
  e.SetParticles(positions, strengths);
  e.Run(velocities.data());
}

const MultipoleStats& ParticleMultipoleEvaluator::stats() const { return engine_->stats(); }

void AddInducedVelocityDirectSingle(const SegmentSet& sources, CoreModel model,
                                    const Eigen::Ref<const Eigen::Matrix3Xd>& targets,
                                    Eigen::Ref<Eigen::Matrix3Xd> velocities,
                                    const ParallelFor& parallel_for) {
  assert(velocities.cols() == targets.cols());
  assert(targets.outerStride() == 3 && velocities.outerStride() == 3);
  fmm::DirectSegments(sources, model, targets.data(), static_cast<int>(targets.cols()),
                      velocities.data(), /*single=*/true, parallel_for);
}

void AddParticleVelocityDirect(const Eigen::Ref<const Eigen::Matrix3Xd>& positions,
                               const Eigen::Ref<const Eigen::Matrix3Xd>& strengths,
                               const Eigen::Ref<const Eigen::Matrix3Xd>& targets,
                               Eigen::Ref<Eigen::Matrix3Xd> velocities, bool single,
                               const ParallelFor& parallel_for) {
  assert(positions.cols() == strengths.cols() && velocities.cols() == targets.cols());
  assert(targets.outerStride() == 3 && velocities.outerStride() == 3);
  fmm::DirectParticles(positions, strengths, targets.data(), static_cast<int>(targets.cols()),
                       velocities.data(), single, parallel_for);
}

}  // namespace rw::core
