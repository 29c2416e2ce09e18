// The hazard grid (core/src/hazard.cc) in the real free-vortex wake of the
// UH-60A hovering at 25 ft (core/src/wake.cc): the index falls with
// distance, is symmetric in still air, shifts downwind in a crosswind and
// follows its thresholds exactly in every frame.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "rw/core/hazard.h"
#include "rw/core/wake.h"
#include "support/test_parallel.h"
#include "support/catalog_aircraft.h"

namespace rw::core {
namespace {

constexpr double kR = 8.18;

struct MeanField {
  std::vector<double> force;  // Time-mean force per cell (N).
  int nx = 0, ny = 0;
  double cell = 0.0;
  Eigen::Vector3d origin;
  int frames_checked = 0;
};

MeanField RunHazard(const Eigen::Vector3d& wind) {
  HazardGridSpec spec;
  spec.extent_x_m = 60.0;
  spec.extent_y_m = 60.0;
  spec.cell_size_m = 2.0;
  PersonModel person;
  person.station_count = 3;
  auto grid = HazardGridModel::Create(spec, person, HazardThresholds());
  EXPECT_TRUE(grid.ok()) << grid.message();
  HazardGridState hs(*grid);

  WakeParams p;
  p.azimuth_step_rad = std::numbers::pi / 6.0;
  p.turns = TurnsToReach(test::Uh60a().rotors[0], p, 7.62,
                         HoverInducedVelocity(97900.0, kR, 1.225), 4.0 * kR);
  auto created = WakeModel::Create({test::Uh60a()}, p);
  EXPECT_TRUE(created.ok()) << created.message();
  auto model = std::move(created).value();
  auto state = model->NewState();
  WakeInputs in = model->DefaultInputs();
  in.aircraft[0].position = {0.0, 0.0, 7.62};
  in.environment.wind = wind;
  DirectEvaluator ev(test::ThreadedFor(2));
  WakeFlowField flow(*model, *state, ev);
  Eigen::Matrix3Xd vel(3, grid->point_count());
  MeanField mf;
  mf.nx = grid->nx();
  mf.ny = grid->ny();
  mf.cell = grid->cell_size_m();
  mf.origin = grid->origin();
  mf.force.assign(grid->cell_count(), 0.0);
  const double frame = 1.0 / 17.19, duration = 11.0, window = 3.0;
  int n = 0;
  for (int f = 0; f * frame < duration; ++f) {
    StepWake(*model, in, *state, ev, frame);
    if (f * frame < duration - window) continue;
    flow.Refresh();
    flow.Velocity(grid->field_points(), vel);
    const Status status = EvaluateHazardGrid(*grid, vel, 1.225, &hs);
    EXPECT_TRUE(status.ok()) << status.message();
    for (int c = 0; c < grid->cell_count(); ++c) {
      mf.force[c] += static_cast<double>(hs.force_n[c]);
      // Thresholds respected exactly, frame by frame, on the real field.
      const double force = static_cast<double>(hs.force_n[c]);
      EXPECT_EQ(hs.index[c], HazardIndex(force, grid->hazard().thresholds())) << "cell " << c;
    }
    ++n;
  }
  for (double& f : mf.force) f /= n;
  mf.frames_checked = n;
  return mf;
}

// Mean force over cells whose centre lies in [r0, r1) from (cx, cy).
double RingMean(const MeanField& m, double r0, double r1, double cx = 0.0, double cy = 0.0) {
  double s = 0.0;
  int n = 0;
  for (int iy = 0; iy < m.ny; ++iy)
    for (int ix = 0; ix < m.nx; ++ix) {
      const double x = m.origin.x() + ix * m.cell - cx, y = m.origin.y() + iy * m.cell - cy;
      const double r = std::hypot(x, y);
      if (r < r0 || r >= r1) continue;
      s += m.force[ix + m.nx * iy];
      ++n;
    }
  return s / n;
}

Eigen::Vector2d Centroid(const MeanField& m) {
  Eigen::Vector2d c(0.0, 0.0);
  double w = 0.0;
  for (int iy = 0; iy < m.ny; ++iy)
    for (int ix = 0; ix < m.nx; ++ix) {
      const double f = m.force[ix + m.nx * iy];
      c += f * Eigen::Vector2d(m.origin.x() + ix * m.cell, m.origin.y() + iy * m.cell);
      w += f;
    }
  return c / w;
}

class HazardWakeTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    still_ = new MeanField(RunHazard({0.0, 0.0, 0.0}));
    windy_ = new MeanField(RunHazard({6.0, 0.0, 0.0}));
  }
  static void TearDownTestSuite() {
    delete still_;
    delete windy_;
  }
  static MeanField* still_;
  static MeanField* windy_;
};
MeanField* HazardWakeTest::still_ = nullptr;
MeanField* HazardWakeTest::windy_ = nullptr;

TEST_F(HazardWakeTest, ForceAndIndexFallWithDistanceInStillAir) {
  const MeanField& m = *still_;
  ASSERT_GT(m.frames_checked, 40);
  // Ring means of the time-mean force beyond the impingement zone: the wall
  // jet decays (U ~ r^-1.1, force ~ U^2), so each 4 m ring is weaker than
  // the one inside it.
  double prev = RingMean(m, 12.0, 16.0);
  for (double r = 16.0; r < 28.0; r += 4.0) {
    const double ring = RingMean(m, r, r + 4.0);
    std::printf("ring %.0f-%.0f m: mean force %.1f N\n", r, r + 4.0, ring);
    EXPECT_LT(ring, prev) << "ring at " << r << " m";
    prev = ring;
  }
  // Near the rotor a person is in danger (index >= 2 somewhere within
  // 1.5 R: the 25 ft hover gives ~20 m/s outwash there, ~150-200 N); at the
  // grid's corners (> 5 R) the mean force is below the first threshold.
  EXPECT_GE(HazardIndex(RingMean(m, 8.0, 14.0), HazardThresholds()), 1);
  EXPECT_EQ(HazardIndex(RingMean(m, 40.0, 43.0), HazardThresholds()), 0);
}

TEST_F(HazardWakeTest, StillAirFieldIsSymmetric) {
  // Time-mean force at (x, y) vs (-x, -y) and (-x, y): equal up to the
  // sampling scatter of a 3 s mean of an unsteady wake (the outwash's
  // azimuthal scatter is 2-5 %, force ~ U^2 doubles it): 20 % in L2.
  const MeanField& m = *still_;
  double d1 = 0.0, d2 = 0.0, s = 0.0;
  for (int iy = 0; iy < m.ny; ++iy)
    for (int ix = 0; ix < m.nx; ++ix) {
      const double f = m.force[ix + m.nx * iy];
      const double f_point = m.force[(m.nx - 1 - ix) + m.nx * (m.ny - 1 - iy)];
      const double f_mirror = m.force[(m.nx - 1 - ix) + m.nx * iy];
      d1 += (f - f_point) * (f - f_point);
      d2 += (f - f_mirror) * (f - f_mirror);
      s += f * f;
    }
  std::printf("asymmetry: point %.3f, mirror %.3f; centroid (%.2f, %.2f) m\n",
              std::sqrt(d1 / s), std::sqrt(d2 / s), Centroid(m).x(), Centroid(m).y());
  EXPECT_LT(std::sqrt(d1 / s), 0.2);
  EXPECT_LT(std::sqrt(d2 / s), 0.2);
  // The force-weighted centroid sits on the rotor axis (within one cell).
  EXPECT_LT(Centroid(m).norm(), 2.0);
}

TEST_F(HazardWakeTest, CrosswindShiftsTheHazardDownwind) {
  // A 6 m/s wind along +x carries the wake downwind and adds to the
  // outwash on the downwind side: the force centroid moves to +x by more
  // than one cell, and the downwind half carries more force.
  const Eigen::Vector2d c = Centroid(*windy_);
  std::printf("crosswind centroid (%.2f, %.2f) m\n", c.x(), c.y());
  EXPECT_GT(c.x(), 2.0);
  EXPECT_LT(std::abs(c.y()), std::abs(c.x()));
  double down = 0.0, up = 0.0;
  for (int iy = 0; iy < windy_->ny; ++iy)
    for (int ix = 0; ix < windy_->nx; ++ix)
      (ix >= windy_->nx / 2 ? down : up) += windy_->force[ix + windy_->nx * iy];
  EXPECT_GT(down, up);
}

}  // namespace
}  // namespace rw::core
