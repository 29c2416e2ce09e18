#include "fmm_tree.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace rw::core::fmm {

void Tree::Build(int n) {
  perm.resize(n);
  recs.resize(n);
  for (int i = 0; i < n; ++i) recs[i] = {{key[3 * i], key[3 * i + 1], key[3 * i + 2]}, i};
  cells.clear();
  leaves.clear();
  cells.reserve(4 * (n / std::max(1, leaf_size)) + 8);
  if (n > 0) {
    BuildRange(0, n);
    for (int q = 0; q < n; ++q) perm[q] = recs[q].i;
    FitRadii(0, 0, n);
  }
}

int Tree::Append(int b, int e, int cells_kept, int leaves_kept) {
  perm.resize(e);
  recs.resize(e);
  for (int i = b; i < e; ++i) recs[i] = {{key[3 * i], key[3 * i + 1], key[3 * i + 2]}, i};
  cells.resize(cells_kept);
  leaves.resize(leaves_kept);
  if (b == e) return -1;
  const int root = BuildRange(b, e);
  for (int q = b; q < e; ++q) perm[q] = recs[q].i;
  FitRadii(root, b, e);
  return root;
}

namespace {

// Bins of the gap search along a cell's longest axis, and the empty run (in
// bins) that makes a gap: at least 7/8 of the cell's extent (or half of it
// when 7/8 of the bins are empty), i.e. an item
// (or group) at least 7 times farther from the rest than the rest is wide.
// Smaller gaps keep the median split: the accuracy model (fmm_accuracy.cc)
// was fitted on median trees, and with half the extent as the rule the
// layered targets of the tests split differently and 1-item leaves reached
// 1.2e-4 at a 1e-4 request.
constexpr int kGapBins = 32;
constexpr int kGapRun = 28;

// Returns the bin (0 .. kGapBins - 1) of key k in [lo, lo + 2 half_width],
// computed on halves so that no difference overflows.
inline int GapBin(double k, double lo, double scale) {
  const double x = (0.5 * k - 0.5 * lo) * scale;
  return x >= kGapBins - 1 ? kGapBins - 1 : static_cast<int>(x);
}

}  // namespace

int Tree::GapSplit(int b, int e, int axis, double lo, double hi) {
  const double half_width = 0.5 * hi - 0.5 * lo;
  if (!(half_width > 0.0)) return -1;
  const double scale = kGapBins / half_width;
  unsigned occupied = 0;
  for (int q = b; q < e; ++q) occupied |= 1u << GapBin(recs[q].k[axis], lo, scale);
  // Bins 0 and kGapBins - 1 hold lo and hi: any empty run lies between.
  int best = 0, best_start = -1;
  for (int i = 1, run = 0; i < kGapBins; ++i) {
    run = (occupied >> i) & 1u ? 0 : run + 1;
    if (run > best) {
      best = run;
      best_start = i - run + 1;
    }
  }
  // Several far items on both sides cut the void into shorter runs: items
  // in at most 4 bins (7/8 of the extent empty) split at the widest run too.
  if (best < kGapRun && !(std::popcount(occupied) <= kGapBins - kGapRun && 2 * best >= kGapBins)) {
    return -1;
  }
  auto left = [axis, lo, scale, best_start](const Rec& x) {
    return GapBin(x.k[axis], lo, scale) < best_start;
  };
  return static_cast<int>(std::partition(recs.begin() + b, recs.begin() + e, left) - recs.begin());
}

void Tree::FitRadii(int first_cell, int b, int e) {
  // The extents in sorted order, so that each cell reads its range in
  // sequence (one gather for the whole tree instead of one per level).
  sorted_ext.resize(6 * static_cast<size_t>(e));
  for (int q = b; q < e; ++q) {
    const double* from = &ext[6 * static_cast<size_t>(perm[q])];
    double* to = &sorted_ext[6 * static_cast<size_t>(q)];
    for (int j = 0; j < 6; ++j) to[j] = from[j];
  }
  for (size_t id = first_cell; id < cells.size(); ++id) {
    Cell& cell = cells[id];
    if (cell.child[0] < 0) continue;  // leaves: BuildRange's exact radius
    double r2 = 0.0;
    const double* x = &sorted_ext[6 * static_cast<size_t>(cell.begin)];
    const double* x_end = &sorted_ext[6 * static_cast<size_t>(cell.end)];
    for (; x < x_end; x += 3) {
      const double dx = x[0] - cell.c[0], dy = x[1] - cell.c[1], dz = x[2] - cell.c[2];
      r2 = std::max(r2, dx * dx + dy * dy + dz * dz);
    }
    cell.r = std::min(cell.r, std::sqrt(r2));
  }
}

double Tree::ExtentRadius(int b, int e, const double* centre) const {
  double r2 = 0.0;
  for (int q = b; q < e; ++q) {
    const int i = recs[q].i;
    for (int end_point = 0; end_point < 2; ++end_point) {
      const double* x = &ext[6 * i + 3 * end_point];
      const double dx = x[0] - centre[0], dy = x[1] - centre[1], dz = x[2] - centre[2];
      r2 = std::max(r2, dx * dx + dy * dy + dz * dz);
    }
  }
  return std::sqrt(r2);
}

int Tree::BuildRange(int b, int e) {
  const int id = static_cast<int>(cells.size());
  cells.emplace_back();
  Cell cell;
  cell.begin = b;
  cell.end = e;
  cell.child[0] = cell.child[1] = -1;
  // The keys' bounds and longest axis.
  double klo[3], khi[3];
  for (int c = 0; c < 3; ++c) {
    klo[c] = std::numeric_limits<double>::infinity();
    khi[c] = -std::numeric_limits<double>::infinity();
  }
  for (int q = b; q < e; ++q) {
    const double* k = recs[q].k;
    for (int c = 0; c < 3; ++c) {
      klo[c] = std::min(klo[c], k[c]);
      khi[c] = std::max(khi[c], k[c]);
    }
  }
  int axis = 0;
  for (int c = 1; c < 3; ++c) {
    if (0.5 * khi[c] - 0.5 * klo[c] > 0.5 * khi[axis] - 0.5 * klo[axis]) axis = c;
  }
  // A gap of at least half the extent splits the cell there, whatever its
  // size: a far item (an outlier) gets cells of its own instead of
  // stretching a leaf, and with it every expansion centre and re-centred
  // coordinate, across the void.
  int mid = e - b >= 2 ? GapSplit(b, e, axis, klo[axis], khi[axis]) : -1;
  if (mid < 0 && e - b <= leaf_size) {
    // Leaf: exact bounding box of the extents, sphere about its centre.
    double lo[3], hi[3];
    for (int c = 0; c < 3; ++c) {
      lo[c] = std::numeric_limits<double>::infinity();
      hi[c] = -std::numeric_limits<double>::infinity();
    }
    double rc_max = 0.0;
    for (int q = b; q < e; ++q) {
      const int i = recs[q].i;
      for (int c = 0; c < 3; ++c) {
        lo[c] = std::min(lo[c], std::min(ext[6 * i + c], ext[6 * i + 3 + c]));
        hi[c] = std::max(hi[c], std::max(ext[6 * i + c], ext[6 * i + 3 + c]));
      }
      if (!rc.empty()) rc_max = std::max(rc_max, rc[i]);
    }
    for (int c = 0; c < 3; ++c) cell.c[c] = 0.5 * lo[c] + 0.5 * hi[c];
    cell.r = ExtentRadius(b, e, cell.c);
    cell.rc_max = rc_max;
    for (int c = 0; c < 3; ++c) {
      cell.lo[c] = lo[c];
      cell.hi[c] = hi[c];
    }
    cells[id] = cell;
    leaves.push_back(id);
    return id;
  }
  // Internal cell: split at the gap, else at the median of the keys'
  // longest extent, or with split_align the multiple of split_align nearest
  // to it (target trees: leaves then fill whole SIMD blocks of the near
  // field); the geometry then follows from the children.
  if (mid < 0) {
    int half = (e - b) / 2;
    if (split_align > 1 && e - b >= 2 * split_align) {
      half = std::clamp((half + split_align / 2) / split_align * split_align, split_align,
                        e - b - split_align);
    }
    mid = b + half;
    std::nth_element(recs.begin() + b, recs.begin() + mid, recs.begin() + e,
                     [axis](const Rec& x, const Rec& y) {
                       const double kx = x.k[axis], ky = y.k[axis];
                       return kx < ky || (kx == ky && x.i < y.i);
                     });
  }
  cell.child[0] = BuildRange(b, mid);
  cell.child[1] = BuildRange(mid, e);
  const Cell& c0 = cells[cell.child[0]];
  const Cell& c1 = cells[cell.child[1]];
  for (int c = 0; c < 3; ++c) {
    cell.lo[c] = std::min(c0.lo[c], c1.lo[c]);
    cell.hi[c] = std::max(c0.hi[c], c1.hi[c]);
    cell.c[c] = 0.5 * cell.lo[c] + 0.5 * cell.hi[c];
  }
  // A sphere holding both children's spheres holds every item; FitRadii
  // then shrinks it to the items' own.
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

}  // namespace rw::core::fmm
