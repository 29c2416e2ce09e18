// The kd-tree of the multipole method, over the sources (segments,
// particles) or the targets: each item has a key point, which the splits
// sort, and an extent (two points), which bounds the cells. A cell whose
// keys leave an empty gap of at least 7/8 of their longest extent is split at
// that gap (whatever its item count: an outlier gets its own cells and does
// not stretch its neighbours' leaf); otherwise a cell of more than
// leaf_size items splits at the median (or a multiple of split_align near
// it) of that extent, ties broken by item index. The tree depends only on
// the inputs.
// Private to rw_core; not thread safe (Build writes the tree).
#ifndef RW_CORE_SRC_FMM_TREE_H_
#define RW_CORE_SRC_FMM_TREE_H_

#include <vector>

namespace rw::core::fmm {

// A cell of a Tree: its geometry and its range of sorted items.
struct Cell {
  double c[3];      // Centre (m).
  double r;         // Radius of the smallest sphere about c holding all its items (m).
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
  // An item's key and index, sorted by the build in place of perm (its
  // splits then read the keys in sequence, not through perm); perm is
  // written from it at the end.
  struct Rec {
    double k[3];
    int i;
  };
  std::vector<Rec> recs;
  std::vector<double> key;  // 3 per item (m).
  std::vector<double> ext;  // 6 per item: both extent points (m).
  std::vector<double> rc;   // Core radius per item (m), or empty.
  int leaf_size = 32;
  int split_align = 1;  // Split sizes rounded to a multiple of this (1: median).

  // Builds the tree over items 0 .. n - 1 from key, ext and rc.
  void Build(int n);
  // Keeps the first cells_kept cells, the first leaves_kept leaves and the
  // sorted items before b, and appends the subtree of items [b, e) (a
  // forest: one root per appended range); returns its root, or -1 if b == e.
  int Append(int b, int e, int cells_kept, int leaves_kept);
  // Appends the cell of the sorted items [b, e) and its subtree (pre-order);
  // returns its id.
  int BuildRange(int b, int e);
  // Partitions the sorted items [b, e) at the widest empty gap of their keys
  // along axis (keys in [lo, hi]) if it spans at least 7/8 of hi - lo
  // (found on 32 bins); returns the first item of the upper side, or -1 if
  // there is no such gap.
  int GapSplit(int b, int e, int axis, double lo, double hi);
  // Returns the radius of the smallest sphere about centre (m) holding both
  // extent points of the sorted items [b, e) (m).
  double ExtentRadius(int b, int e, const double* centre) const;
  // Sets the radius of every internal cell from first_cell on (the subtree
  // of the sorted items [b, e)) to that of its items' extents about its
  // centre, not that of the sphere holding both children's spheres: a cell
  // pair that the opening criterion rejects on the wider sphere is split
  // into many child pairs (BM_Particles, N = 10^5: 3.74e5 translations with
  // the children's spheres, 1.73e5 with the items'; core/README.md).
  void FitRadii(int first_cell, int b, int e);
  std::vector<double> sorted_ext;  // Scratch of FitRadii: ext in sorted order.
};

}  // namespace rw::core::fmm

#endif  // RW_CORE_SRC_FMM_TREE_H_
