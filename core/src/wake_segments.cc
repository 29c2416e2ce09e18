// The wake's segment sets (wake_internal.h): the wake of a state's nodes or
// of a frame step's stage geometry as straight cored segments plus their
// images in the ground plane, with the coarser far wake's merged chords and
// the merged filaments' connecting segments.
#include <cassert>

#include "wake_internal.h"

namespace rw::core::internal {

namespace {

// Accumulates segments between two kept markers into one: the arc-length
// mean of their circulation and core radius (a single segment passes
// through unchanged, bit for bit).
struct Merged {
  int n = 0;
  double g = 0.0, rc = 0.0;        // The single segment's (n == 1).
  double gl = 0.0, rcl = 0.0, l = 0.0, gsum = 0.0, rcsum = 0.0;
  void Add(double gi, double rci, double li) {
    if (n == 0) {
      g = gi;
      rc = rci;
    }
    ++n;
    gl += gi * li;
    rcl += rci * li;
    l += li;
    gsum += gi;
    rcsum += rci;
  }
  double Gamma() const { return n == 1 ? g : (l > 0.0 ? gl / l : gsum / n); }
  double CoreRadius() const { return n == 1 ? rc : (l > 0.0 ? rcl / l : rcsum / n); }
};

// Appends a segment and, with a ground plane, its mirror image in the plane
// z = deck with the opposite circulation (no flow through the plane). The
// frame-step (real-time) wake leaves out segments of exactly zero
// circulation (cut or silenced: ~10 % of a 50-turn ground-effect wake),
// which induce nothing; the fine-step wake keeps them.
void Emit(const WakeModel& m, const WakeData& s, const Eigen::Vector3d& a,
          const Eigen::Vector3d& b, double g, double rc, SegmentSet* out) {
  if (g == 0.0 && m.params().release_steps_per_convection_step > 1) return;
  out->Push(a, b, g, rc);
  if (m.params().ground_plane) {
    const double h2 = 2.0 * s.env.deck_height_m;
    out->Push(Eigen::Vector3d(a.x(), a.y(), h2 - a.z()), Eigen::Vector3d(b.x(), b.y(), h2 - b.z()),
              -g, rc);
  }
}

}  // namespace

// Builds the segments of the wake whose node positions are pos (same slot
// layout as the state's nodes). If new_tips is given (one column per
// filament), each filament is extended by a segment from new_tips.col(f) to
// its node 0: the blade has moved on while node 0 was convected.
void Build(const WakeModel& m, const WakeData& s, const Eigen::Matrix3Xd& pos,
           const Eigen::Matrix3Xd* new_tips, SegmentSet* out) {
  out->Clear();
  const int nf = s.filament_count;
  for (int f = 0; f < nf; ++f) {
    const int rotor = m.filaments()[f].rotor;
    const double gb = s.gamma_bound[rotor];
    const double rc0 = m.rotors()[rotor].initial_core_radius_m;
    if (new_tips != nullptr) {
      Emit(m, s, new_tips->col(f), pos.col(s.Slot(f, 0)), Sign(m, f) * gb, rc0, out);
    }
    int ka = 0;
    Merged acc;
    const int last = LastNode(m, s, f);
    for (int k = 0; k < last; ++k) {
      double g, rc;
      Segment(m, s, f, k, &g, &rc);
      const Eigen::Vector3d a = pos.col(s.Slot(f, k)), b = pos.col(s.Slot(f, k + 1));
      acc.Add(g, rc, (b - a).norm());
      if (!KeptSource(m, s.steps, k + 1, s.live)) continue;
      Emit(m, s, pos.col(s.Slot(f, ka)), b, acc.Gamma(), acc.CoreRadius(), out);
      acc = Merged();
      ka = k + 1;
    }
    // The bound vortex closes the root and tip trailers of a blade.
    if (m.filaments()[f].root) {
      const Eigen::Vector3d root = new_tips ? new_tips->col(f) : pos.col(s.Slot(f, 0));
      const Eigen::Vector3d tip = new_tips ? new_tips->col(f - 1) : pos.col(s.Slot(f - 1, 0));
      Emit(m, s, root, tip, -Sign(m, f) * gb, rc0, out);
    }
  }
  // The connecting segments of the merged filaments, carrying the ended
  // filament's last circulation on to the filament it joins.
  for (const WakeModel::FilamentMerge& mg : m.merges()) {
    if (mg.node > s.live) continue;
    double g, rc;
    Segment(m, s, mg.source, mg.node - 1, &g, &rc);
    Emit(m, s, pos.col(s.Slot(mg.source, mg.node)), pos.col(s.Slot(mg.target, mg.node - mg.offset)),
         g, rc, out);
  }
}

namespace {

// Appends the segments of filament f of a frame step's stage geometry
// (BuildStage) to out: its young segments, its existing ones (from node
// old_from on to old_out instead, if given), and the bound vortex of a root
// trailer.
void BuildStageFilament(const WakeModel& m, const WakeData& s, int f, int ny,
                        const Eigen::Matrix3Xd& young, const Eigen::Matrix3Xd& pos,
                        double age_shift, SegmentSet* out, int old_from, SegmentSet* old_out) {
  const int kk = m.params().release_steps_per_convection_step;
  const int n = m.segments_per_filament();
  const double h = m.time_step_s();
  auto newest = [&](int g) -> Eigen::Vector3d {
    return ny > 0 ? Eigen::Vector3d(young.col(g * kk)) : Eigen::Vector3d(pos.col(s.Slot(g, 0)));
  };
  const int rotor = m.filaments()[f].rotor;
  const double gb = s.gamma_bound[rotor];
  const double sign = Sign(m, f);
  for (int i = 0; i < ny && i < n; ++i) {
    const Eigen::Vector3d b =
        i + 1 < ny ? Eigen::Vector3d(young.col(f * kk + i + 1)) : Eigen::Vector3d(pos.col(s.Slot(f, 0)));
    Emit(m, s, young.col(f * kk + i), b, sign * gb * Fade(m, i),
         CoreRadius(m, rotor, gb, (i + 0.5) * h), out);
  }
  // Oldest node of this geometry (and of the filament, if merged).
  const int last = std::min(std::min(s.live, n - ny), m.end_node(f));
  int ka = 0;
  Merged acc;
  for (int k = 0; k < last; ++k) {
    const int sl = s.Slot(f, k), sl1 = s.Slot(f, k + 1);
    double g, rc;
    StageSegment(m, s, f, k, ny, age_shift, &g, &rc);
    acc.Add(g, rc, (pos.col(sl1) - pos.col(sl)).norm());
    if (!KeptSource(m, s.steps, k + 1, last)) continue;
    Emit(m, s, pos.col(s.Slot(f, ka)), pos.col(sl1), acc.Gamma(), acc.CoreRadius(),
         old_out != nullptr && ka >= old_from ? old_out : out);
    acc = Merged();
    ka = k + 1;
  }
  if (m.filaments()[f].root) {
    Emit(m, s, newest(f), newest(f - 1), -sign * gb, m.rotors()[rotor].initial_core_radius_m,
         out);
  }
}

// Appends the segments of in to out. REQUIRES: room in out.
void Append(const SegmentSet& in, SegmentSet* out) {
  const int n = in.size(), at = out->size();
  assert(at + n <= out->capacity());
  out->a.middleCols(at, n) = in.a.leftCols(n);
  out->b.middleCols(at, n) = in.b.leftCols(n);
  out->gamma.segment(at, n) = in.gamma.head(n);
  out->core_radius.segment(at, n) = in.core_radius.head(n);
  out->count = at + n;
}

}  // namespace

// Builds the wake of a frame step at one of its stage times: filament f is
// the ny young nodes young.col(f K + i) (i = 0 on the blade, i released i
// release steps ago, age i h), followed by the existing nodes pos.col(slot)
// (aged by age_shift; existing segment k is segment ny + k of the
// filament, so its fade is that of the stage time). Segments that would
// lie beyond the fully grown length are left out: they are dropped at the
// end of the step. ny = 0 gives the geometry Build gives without new_tips.
// The filaments are built one per chunk of parallel_for into
// s.filament_segments and appended in filament order: the same segments in
// the same order as one loop over the filaments.
void BuildStage(const WakeModel& m, WakeData& s, int ny, const Eigen::Matrix3Xd& young,
                const Eigen::Matrix3Xd& pos, double age_shift, const ParallelFor& parallel_for,
                SegmentSet* out, int old_from, SegmentSet* old_out) {
  const int nf = s.filament_count;
  const int n = m.segments_per_filament();
  // The chunk body captures one pointer, so the ParallelFor's
  // std::function does not allocate.
  struct Job {
    const WakeModel& m;
    WakeData& s;
    int ny;
    const Eigen::Matrix3Xd& young;
    const Eigen::Matrix3Xd& pos;
    double age_shift;
    int old_from;
    bool split;
    void Run(int f) const {
      SegmentSet& part = s.filament_segments[f];
      part.Clear();
      SegmentSet* old_part = split ? &s.filament_old_segments[f] : nullptr;
      if (split) old_part->Clear();
      BuildStageFilament(m, s, f, ny, young, pos, age_shift, &part, old_from, old_part);
    }
  };
  const Job job{m, s, ny, young, pos, age_shift, old_from, old_out != nullptr};
  const Job* jp = &job;
  parallel_for(nf, [jp](int f) { jp->Run(f); });
  out->Clear();
  for (int f = 0; f < nf; ++f) Append(s.filament_segments[f], out);
  if (old_out != nullptr) {
    old_out->Clear();
    for (int f = 0; f < nf; ++f) Append(s.filament_old_segments[f], old_out);
  }
  // Connecting segments of the merged filaments (see Build).
  for (const WakeModel::FilamentMerge& mg : m.merges()) {
    if (mg.node > std::min(s.live, n - ny)) continue;
    double g, rc;
    StageSegment(m, s, mg.source, mg.node - 1, ny, age_shift, &g, &rc);
    Emit(m, s, pos.col(s.Slot(mg.source, mg.node)), pos.col(s.Slot(mg.target, mg.node - mg.offset)),
         g, rc, old_out != nullptr && mg.node - 1 >= old_from ? old_out : out);
  }
}

}  // namespace rw::core::internal
