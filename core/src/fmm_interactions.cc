#include <algorithm>
#include <cmath>

#include "fmm_engine.h"

namespace rw::core::fmm {

void Lists::Compress(int target_cells) {
  // off[] counts, then prefix sums; cursor[] is each target's write position.
  off.assign(target_cells + 1, 0);
  for (int t : pair_t) ++off[t + 1];
  for (int t = 0; t < target_cells; ++t) off[t + 1] += off[t];
  src.resize(pair_s.size());
  cursor.assign(off.begin(), off.end() - 1);
  for (size_t q = 0; q < pair_t.size(); ++q) src[cursor[pair_t[q]]++] = pair_s[q];
}

void Engine::Traverse(int t, int s) {
  const Cell& a = tgt_.cells[t];
  const Cell& b = src_.cells[s];
  const double dx = a.c[0] - b.c[0], dy = a.c[1] - b.c[1], dz = a.c[2] - b.c[2];
  const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
  // Cells wider than kMaxExpansionRadiusM never enter an expansion (their
  // powers of r would overflow); their children do.
  if (a.r + b.r < mac_.theta * d && d - a.r - b.r >= core_factor_ * b.rc_max &&
      std::max(a.r, b.r) <= kMaxExpansionRadiusM &&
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

bool Engine::LinesClear(const Cell& a, const Cell& b) const {
  const double cx = a.c[0], cy = a.c[1], cz = a.c[2];
  for (int q = b.begin; q < b.end; ++q) {
    const double r1x = cx - seg_d_.ax[q], r1y = cy - seg_d_.ay[q], r1z = cz - seg_d_.az[q];
    const double lx = seg_d_.lx[q], ly = seg_d_.ly[q], lz = seg_d_.lz[q];
    const double ux = ly * r1z - lz * r1y, uy = lz * r1x - lx * r1z, uz = lx * r1y - ly * r1x;
    const double h = std::sqrt((ux * ux + uy * uy + uz * uz) * seg_d_.inv_l2[q]);
    if (h - a.r < core_factor_ * src_.rc[src_.perm[q]]) return false;
  }
  return true;
}

}  // namespace rw::core::fmm
