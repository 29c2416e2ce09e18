#include "fmm_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rw::core::fmm {

void Tree::Build(int n) {
  perm.resize(n);
  for (int i = 0; i < n; ++i) perm[i] = i;
  cells.clear();
  leaves.clear();
  cells.reserve(4 * (n / std::max(1, leaf_size)) + 8);
  if (n > 0) BuildRange(0, n);
}

int Tree::BuildRange(int b, int e) {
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

}  // namespace rw::core::fmm
