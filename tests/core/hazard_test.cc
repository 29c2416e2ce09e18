// Tests of the hazard index model (core/src/hazard.cc): the force on the
// standard person against closed forms, the thresholds at their exact
// boundaries, the grid's layout, symmetry and behaviour in a synthetic
// rotorwash wall jet, determinism, no allocation per frame, and bad input.
#include "rw/core/hazard.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

// Counts heap allocations in a window: every malloc/calloc/realloc of the
// process (operator new and Eigen's aligned allocator both end in malloc) goes
// through these glibc interposers while g_count_allocs is set.
namespace {
std::atomic<bool> g_count_allocs{false};
std::atomic<long> g_allocs{0};
}  // namespace
extern "C" {
void* __libc_malloc(size_t size);
void* __libc_calloc(size_t n, size_t size);
void* __libc_realloc(void* p, size_t size);
void* malloc(size_t size) {
  if (g_count_allocs.load(std::memory_order_relaxed)) g_allocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(size_t n, size_t size) {
  if (g_count_allocs.load(std::memory_order_relaxed)) g_allocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
void* realloc(void* p, size_t size) {
  if (g_count_allocs.load(std::memory_order_relaxed)) g_allocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}
}

namespace rw::core {
namespace {

constexpr double kRho = 1.225;  // Sea-level ISA air density (kg/m^3).
constexpr double kEps = std::numeric_limits<double>::epsilon();

HazardGridModel MakeGrid(const HazardGridSpec& spec = {}, const PersonModel& person = {},
                         const HazardThresholds& thresholds = {}) {
  Result<HazardGridModel> m = HazardGridModel::Create(spec, person, thresholds);
  EXPECT_TRUE(m.ok()) << m.message();
  return std::move(m).value();
}

HazardModel MakeHazard(const PersonModel& person = {}, const HazardThresholds& thresholds = {}) {
  Result<HazardModel> m = HazardModel::Create(person, thresholds);
  EXPECT_TRUE(m.ok()) << m.message();
  return std::move(m).value();
}

// The person's force in a uniform wind u (m/s, site frame).
PersonHazardResult PersonInUniformWind(const HazardModel& hazard, const Eigen::Vector3d& u,
                                       double heading_rad = 0.0) {
  Eigen::Matrix3Xd vel(3, hazard.person_point_count());
  vel.colwise() = u;
  PersonHazardResult r;
  const Status status = hazard.EvaluatePerson(vel, kRho, heading_rad, &r);
  EXPECT_TRUE(status.ok()) << status.message();
  return r;
}

// A synthetic axisymmetric radial wall jet centred on (cx, cy) at ground height
// zg: u_r = U0 (r0 / r)^1.1 exp(-(z - zg) / delta) outside the impingement
// radius r0 (the r^-1.1 decay of PHYSICS.md's wall jets), u_r growing linearly
// from the axis inside it, and a downwash w = -U0 exp(-r^2 / r0^2) exp(...)
// (vertical, so it must not count), plus a uniform wind.
struct WallJet {
  double u0 = 35.0;     // Peak outwash at r0 on the ground (m/s).
  double r0 = 8.0;      // Impingement radius (m), about one UH-60A rotor radius.
  double delta = 3.0;   // e-folding height of the outwash (m).
  double cx = 0.0;      // Centre x (m).
  double cy = 0.0;      // Centre y (m).
  double zg = 0.0;      // Ground height (m).
  Eigen::Vector3d wind{0.0, 0.0, 0.0};  // Uniform wind added (m/s).

  Eigen::Vector3d operator()(const Eigen::Vector3d& p) const {
    const double x = p.x() - cx;
    const double y = p.y() - cy;
    // sqrt(x*x + y*y) is symmetric in the signs of x and y and in swapping them,
    // bit for bit (IEEE addition commutes, squares ignore the sign).
    const double r = std::sqrt(x * x + y * y);
    const double decay = std::exp(-(p.z() - zg) / delta);
    const double g = r < r0 ? r / r0 : std::pow(r0 / r, 1.1);
    const double ur = u0 * g * decay;
    Eigen::Vector3d v(0.0, 0.0, -u0 * std::exp(-r * r / (r0 * r0)) * decay);
    if (r > 0.0) {
      v.x() = ur * (x / r);
      v.y() = ur * (y / r);
    }
    return v + wind;
  }
};

template <typename Flow>
Eigen::Matrix3Xd FlowAt(const Eigen::Matrix3Xd& points, const Flow& flow) {
  Eigen::Matrix3Xd v(3, points.cols());
  for (int j = 0; j < points.cols(); ++j) v.col(j) = flow(Eigen::Vector3d(points.col(j)));
  return v;
}

HazardGridState EvaluateGrid(const HazardGridModel& model, const Eigen::Matrix3Xd& velocities) {
  HazardGridState state(model);
  const Status status = EvaluateHazardGrid(model, velocities, kRho, &state);
  EXPECT_TRUE(status.ok()) << status.message();
  return state;
}

// ---------------------------------------------------------------- person model

TEST(PersonModel, DefaultFrontalAreaAndProfile) {
  const PersonModel p;
  // 0.85*0.30 + 0.70*0.44 + 0.25*0.18; the three products and two sums round
  // at most 5 times (< 1e-15 m^2).
  EXPECT_NEAR(p.FrontalArea(), 0.608, 1e-15);
  EXPECT_GE(p.FrontalArea(), 0.6);
  EXPECT_LE(p.FrontalArea(), 0.7);
  EXPECT_EQ(p.Width(0.0), 0.30);
  EXPECT_EQ(p.Width(0.85), 0.30);  // A band includes its top.
  EXPECT_EQ(p.Width(0.86), 0.44);
  EXPECT_EQ(p.Width(1.7), 0.18);
  EXPECT_EQ(p.Width(1.81), 0.0);
  EXPECT_EQ(p.Width(-0.01), 0.0);
  // Band [0.6, 0.9] is 0.25 m of legs and 0.05 m of torso.
  EXPECT_NEAR(p.MeanWidth(0.6, 0.9), (0.25 * 0.30 + 0.05 * 0.44) / 0.3, 1e-15);
  EXPECT_TRUE(ValidatePersonModel(p).ok());
}

TEST(HazardModel, StationsAtBandMidpoints) {
  const HazardModel h = MakeHazard();
  ASSERT_EQ(h.station_count(), 6);
  const double expected[6] = {0.15, 0.45, 0.75, 1.05, 1.35, 1.65};
  double sum = 0.0;
  for (int k = 0; k < 6; ++k) {
    // h k / K and its midpoint round at most 3 times at ~1 m (< 1e-15 m).
    EXPECT_NEAR(h.station_height(k), expected[k], 1e-15) << k;
    sum += h.station_weight(k);
  }
  // The weights 0.5 Cd w_k dz add up to 0.5 Cd A (a dozen roundings at ~0.3).
  EXPECT_NEAR(sum, 0.5 * 1.1 * 0.608, 1e-14);
  // Stations wholly inside the legs or the torso carry the plain segment width.
  EXPECT_NEAR(h.station_weight(0), 0.5 * 1.1 * 0.30 * 0.3, 1e-15);
  EXPECT_NEAR(h.station_weight(3), 0.5 * 1.1 * 0.44 * 0.3, 1e-15);
}

// ------------------------------------------------------------------ the force

TEST(HazardForce, UniformWindIsHalfRhoU2CdA) {
  for (int k_count : {1, 6, 7, 13}) {
    PersonModel person;
    person.station_count = k_count;
    const HazardModel h = MakeHazard(person);
    // |U_h| = 12 m/s in an arbitrary horizontal direction, plus a vertical
    // component that must not count.
    const Eigen::Vector3d u(7.2, -9.6, 4.0);
    const double expected = 0.5 * kRho * 144.0 * 1.1 * person.FrontalArea();
    const PersonHazardResult r = PersonInUniformWind(h, u);
    // Exact up to round-off: each of the K band integrals, weights and
    // products rounds a few times (relative 2^-53 each), so (K + 8) * 4 eps
    // bounds the relative error with a wide margin.
    const double tol = (k_count + 8) * 4 * kEps * expected;
    EXPECT_NEAR(r.force_n, expected, tol) << "K = " << k_count;
    // In a uniform wind all station drags point the same way, so the vector sum
    // has the full magnitude.
    EXPECT_NEAR(r.force_vector_n.norm(), expected, tol);
    EXPECT_NEAR(r.force_vector_n.x() / r.force_vector_n.norm(), 0.6, 1e-12);

    // The grid gives the same force in every cell.
    HazardGridSpec spec;
    spec.extent_x_m = 4.0;
    spec.extent_y_m = 3.0;
    const HazardGridModel g = MakeGrid(spec, person);
    Eigen::Matrix3Xd vel(3, g.point_count());
    vel.colwise() = u;
    const HazardGridState s = EvaluateGrid(g, vel);
    for (int c = 0; c < g.cell_count(); ++c) {
      // The state stores floats: relative rounding 2^-24 on top of the above.
      EXPECT_NEAR(s.force_n[c], expected, tol + expected * 6e-8) << c;
    }
  }
}

TEST(HazardForce, VerticalFlowGivesZeroForce) {
  const HazardModel h = MakeHazard();
  const PersonHazardResult r = PersonInUniformWind(h, Eigen::Vector3d(0.0, 0.0, -30.0));
  EXPECT_EQ(r.force_n, 0.0);
  EXPECT_EQ(r.index, 0);
  EXPECT_EQ(r.overturning_moment_nm, 0.0);
  EXPECT_EQ(r.centre_of_pressure_m, 0.0);
  const HazardGridModel g = MakeGrid();
  Eigen::Matrix3Xd vel(3, g.point_count());
  vel.colwise() = Eigen::Vector3d(0.0, 0.0, 45.0);
  const HazardGridState s = EvaluateGrid(g, vel);
  EXPECT_EQ(s.cells_per_index[0], g.cell_count());
  EXPECT_EQ(*std::max_element(s.force_n.begin(), s.force_n.end()), 0.0f);
}

TEST(HazardForce, CentreOfPressureRisesWithAGrowingProfile) {
  const PersonModel p;
  const HazardModel h = MakeHazard(p);
  const PersonHazardResult uniform = PersonInUniformWind(h, Eigen::Vector3d(10.0, 0.0, 0.0));
  // In a uniform wind the centre of pressure is the centroid of the frontal
  // area. The exact centroid of the default profile is
  // sum w (top^2 - bottom^2) / 2 / A; the midpoint stations are exact in bands
  // of constant width and, in a band holding a width jump dw, off by at most
  // |dw| dz^2 / 8 in moment, so |error| <= sum |dw| dz^2 / (8 A).
  const double area = p.FrontalArea();
  const double exact = (0.30 * 0.85 * 0.85 + 0.44 * (1.55 * 1.55 - 0.85 * 0.85) + 0.18 * (1.8 * 1.8 - 1.55 * 1.55)) /
                       (2.0 * area);
  const double dz = 0.3;
  const double bound = ((0.44 - 0.30) + (0.44 - 0.18)) * dz * dz / (8.0 * area);
  EXPECT_NEAR(uniform.centre_of_pressure_m, exact, bound);
  EXPECT_NEAR(uniform.overturning_moment_nm, uniform.force_n * uniform.centre_of_pressure_m,
              1e-12 * uniform.overturning_moment_nm);

  // A wind that grows with height (a boundary-layer-like U ~ z) loads the upper
  // body more: the centre of pressure rises.
  Eigen::Matrix3Xd points(3, h.person_point_count());
  h.PersonPoints(Eigen::Vector3d(2.0, -3.0, 0.5), points);
  Eigen::Matrix3Xd vel(3, points.cols());
  for (int j = 0; j < points.cols(); ++j) vel.col(j) = Eigen::Vector3d(8.0 * (points(2, j) - 0.5), 0.0, 0.0);
  PersonHazardResult growing;
  ASSERT_TRUE(h.EvaluatePerson(vel, kRho, 0.0, &growing).ok());
  // A shift of many centimetres, far above round-off.
  EXPECT_GT(growing.centre_of_pressure_m, uniform.centre_of_pressure_m + 0.1);
  // And a wall-jet-like profile that decays with height lowers it.
  for (int j = 0; j < points.cols(); ++j) {
    vel.col(j) = Eigen::Vector3d(20.0 * std::exp(-(points(2, j) - 0.5)), 0.0, 0.0);
  }
  PersonHazardResult decaying;
  ASSERT_TRUE(h.EvaluatePerson(vel, kRho, 0.0, &decaying).ok());
  EXPECT_LT(decaying.centre_of_pressure_m, uniform.centre_of_pressure_m - 0.1);
}

// -------------------------------------------------------------- the thresholds

TEST(HazardIndex, BoundariesAreExactOnBothSides) {
  const HazardThresholds t;
  EXPECT_EQ(HazardIndex(0.0, t), 0);
  for (int i = 0; i < 3; ++i) {
    const double ti = t.force_n[i];
    // Convention: a force equal to a threshold reaches it.
    EXPECT_EQ(HazardIndex(ti, t), i + 1) << ti;
    EXPECT_EQ(HazardIndex(std::nextafter(ti, 0.0), t), i) << ti;
  }
  EXPECT_EQ(HazardIndex(1e6, t), 3);
  // Non-finite forces are numerical trouble: the conservative answer.
  EXPECT_EQ(HazardIndex(std::numeric_limits<double>::quiet_NaN(), t), 3);
  EXPECT_EQ(HazardIndex(std::numeric_limits<double>::infinity(), t), 3);
}

TEST(HazardIndex, ThresholdWindSpeedsGiveTheirIndex) {
  const PersonModel p;
  const HazardThresholds t;
  const HazardModel h = MakeHazard(p, t);
  HazardGridSpec spec;
  spec.extent_x_m = 2.0;
  spec.extent_y_m = 2.0;
  const HazardGridModel g = MakeGrid(spec, p, t);
  HazardGridState s(g);
  Eigen::Matrix3Xd vel(3, g.point_count());
  for (int i = 0; i < 3; ++i) {
    // The speed whose uniform wind produces exactly threshold i.
    const double u = std::sqrt(2.0 * t.force_n[i] / (kRho * p.drag_coefficient * p.FrontalArea()));
    const PersonHazardResult at = PersonInUniformWind(h, Eigen::Vector3d(u, 0.0, 0.0));
    // The force at that speed is the threshold up to round-off (< 1e-14 relative).
    EXPECT_NEAR(at.force_n, t.force_n[i], 1e-14 * t.force_n[i]);
    // 1e-13 relative in speed (2e-13 in force) is far beyond that round-off, so
    // the index must be exactly i + 1 just above and i just below.
    EXPECT_EQ(PersonInUniformWind(h, Eigen::Vector3d(u * (1.0 + 1e-13), 0.0, 0.0)).index, i + 1);
    EXPECT_EQ(PersonInUniformWind(h, Eigen::Vector3d(u * (1.0 - 1e-13), 0.0, 0.0)).index, i);
    // 0.1 % less speed is 0.2 % less force: the index below.
    EXPECT_EQ(PersonInUniformWind(h, Eigen::Vector3d(0.0, -u * 0.999, 0.0)).index, i);
    // The grid computes its index from the double force, not the stored float
    // (which rounds by 6e-8, more than the 2e-13 margin here).
    vel.colwise() = Eigen::Vector3d(u * (1.0 + 1e-13), 0.0, 0.0);
    ASSERT_TRUE(EvaluateHazardGrid(g, vel, kRho, &s).ok());
    EXPECT_EQ(s.cells_per_index[i + 1], g.cell_count());
    vel.colwise() = Eigen::Vector3d(u * (1.0 - 1e-13), 0.0, 0.0);
    ASSERT_TRUE(EvaluateHazardGrid(g, vel, kRho, &s).ok());
    EXPECT_EQ(s.cells_per_index[i], g.cell_count());
  }
}

TEST(HazardIndex, DefaultThresholdsBracketTheTippingForce) {
  const PersonModel p;
  const HazardThresholds t;
  // m g b / h at h = 1 m: 77 * 9.80665 * 0.15 / 1.0 = 113.3 N.
  const double at_1m = TippingForce(p, 1.0);
  EXPECT_NEAR(at_1m, 77.0 * 9.80665 * 0.15, 1e-12);
  EXPECT_GT(at_1m, t.force_n[0]);
  EXPECT_LT(at_1m, t.force_n[1]);
  // At the centre of pressure of a uniform wind on the default profile (0.911
  // m) it is 124 N: still between thresholds 1 and 2. So index 1 means
  // "can be pushed over if caught unbraced", index 2 "beyond the tipping force".
  const HazardModel h = MakeHazard(p, t);
  const double cp = PersonInUniformWind(h, Eigen::Vector3d(10.0, 0.0, 0.0)).centre_of_pressure_m;
  const double at_cp = TippingForce(p, cp);
  EXPECT_EQ(HazardIndex(at_1m, t), 1);
  EXPECT_EQ(HazardIndex(at_cp, t), 1);
  // The FAA EB 105A caution speed gives a force in the same band.
  const double faa = PersonInUniformWind(h, Eigen::Vector3d(kFaaEb105aCautionSpeedMps, 0.0, 0.0)).force_n;
  EXPECT_EQ(HazardIndex(faa, t), 1) << faa;
}

// ------------------------------------------------------------------- a person

TEST(PersonHazard, PointsWindAndBodyFrameComponents) {
  const HazardModel h = MakeHazard();
  const Eigen::Vector3d feet(12.0, -4.0, 3.5);
  Eigen::Matrix3Xd points(3, h.person_point_count());
  h.PersonPoints(feet, points);
  for (int k = 0; k < h.station_count(); ++k) {
    EXPECT_EQ(points(0, k), feet.x());
    EXPECT_EQ(points(1, k), feet.y());
    EXPECT_NEAR(points(2, k), feet.z() + h.station_height(k), 1e-15 * 8);  // Rounding at ~5 m.
  }
  EXPECT_NEAR(points(2, h.station_count()), feet.z() + 0.9, 1e-15 * 8);

  // A wind that grows linearly with height: the wind reported is the one at
  // mid height (0.9 m above the feet), not a station's.
  Eigen::Matrix3Xd vel(3, points.cols());
  for (int j = 0; j < points.cols(); ++j) vel.col(j) = Eigen::Vector3d(0.0, 10.0 * (points(2, j) - feet.z()), 1.0);
  PersonHazardResult r;
  ASSERT_TRUE(h.EvaluatePerson(vel, kRho, 0.0, &r).ok());
  EXPECT_NEAR(r.wind_at_person.y(), 9.0, 1e-13);
  EXPECT_EQ(r.wind_at_person.z(), 1.0);

  // Wind along +x on a person facing +x pushes it forward; facing +y (heading
  // pi/2) the push is to its right (negative left component). The rotation
  // rounds at 1e-16 relative; cos(pi/2) ~ 6e-17 leaks that much across.
  const double f = PersonInUniformWind(h, Eigen::Vector3d(15.0, 0.0, 0.0)).force_n;
  const PersonHazardResult facing = PersonInUniformWind(h, Eigen::Vector3d(15.0, 0.0, 0.0), 0.0);
  EXPECT_NEAR(facing.force_forward_n, f, 1e-12 * f);
  EXPECT_NEAR(facing.force_left_n, 0.0, 1e-12 * f);
  const PersonHazardResult side = PersonInUniformWind(h, Eigen::Vector3d(15.0, 0.0, 0.0), std::numbers::pi / 2);
  EXPECT_NEAR(side.force_forward_n, 0.0, 1e-12 * f);
  EXPECT_NEAR(side.force_left_n, -f, 1e-12 * f);
}

TEST(PersonHazard, SameBitsAsTheGridCellInTheSameFlow) {
  const HazardGridModel g = MakeGrid();
  const WallJet jet;
  const Eigen::Matrix3Xd vel = FlowAt(g.field_points(), jet);
  const HazardGridState s = EvaluateGrid(g, vel);
  const HazardModel& h = g.hazard();
  for (int cell : {0, g.CellIndex(37, 21), g.CellIndex(30, 30)}) {
    Eigen::Matrix3Xd points(3, h.person_point_count());
    h.PersonPoints(g.field_points().col(g.PointIndex(cell, 0)) - Eigen::Vector3d(0, 0, h.station_height(0)), points);
    PersonHazardResult r;
    ASSERT_TRUE(h.EvaluatePerson(FlowAt(points, jet), kRho, 0.3, &r).ok());
    // The same summation on the same velocities gives the same bits.
    EXPECT_EQ(static_cast<float>(r.force_n), s.force_n[cell]);
    EXPECT_EQ(r.index, s.index[cell]);
  }
}

TEST(PersonHazard, BadInputIsRejectedWithAMessage) {
  const HazardModel h = MakeHazard();
  PersonHazardResult r;
  Eigen::Matrix3Xd vel = Eigen::Matrix3Xd::Zero(3, h.station_count());  // Missing the mid point.
  Status status = h.EvaluatePerson(vel, kRho, 0.0, &r);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("need 7"), std::string::npos) << status.message();
  vel = Eigen::Matrix3Xd::Zero(3, h.person_point_count());
  status = h.EvaluatePerson(vel, 0.0, 0.0, &r);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("air density"), std::string::npos) << status.message();
  EXPECT_FALSE(h.EvaluatePerson(vel, std::nan(""), 0.0, &r).ok());
  status = h.EvaluatePerson(vel, kRho, std::numeric_limits<double>::infinity(), &r);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("heading_rad"), std::string::npos) << status.message();
  EXPECT_TRUE(h.EvaluatePerson(vel, kRho, 0.0, &r).ok());
}

// -------------------------------------------------------------------- the grid

TEST(HazardGrid, DefaultLayout) {
  HazardGridSpec spec;
  spec.centre_m = Eigen::Vector2d(10.0, -20.0);
  spec.deck_height_m = 2.5;
  const HazardGridModel g = MakeGrid(spec);
  EXPECT_EQ(g.nx(), 60);
  EXPECT_EQ(g.ny(), 60);
  EXPECT_EQ(g.point_count(), 21600);
  EXPECT_EQ(g.field_points().cols(), 21600);
  // Centre of cell [0, 0]: half a cell in from the corner at centre - extent / 2.
  EXPECT_EQ(g.origin(), Eigen::Vector3d(10.0 - 29.5, -20.0 - 29.5, 2.5));
  // Row-major cells (ICD ix + nx iy), the K stations of a cell adjacent.
  const int cell = g.CellIndex(7, 11);
  EXPECT_EQ(cell, 7 + 60 * 11);
  for (int k = 0; k < 6; ++k) {
    const Eigen::Vector3d p = g.field_points().col(g.PointIndex(cell, k));
    EXPECT_EQ(g.PointIndex(cell, k), 6 * cell + k);
    EXPECT_EQ(p.x(), g.origin().x() + 7.0);
    EXPECT_EQ(p.y(), g.origin().y() + 11.0);
    EXPECT_NEAR(p.z(), 2.5 + 0.15 + 0.3 * k, 1e-14);  // Rounding of sums at ~4 m.
  }
  const std::array<float, 3> tf = g.thresholds_float();
  EXPECT_EQ(tf[0], 67.0f);
  EXPECT_EQ(tf[2], 267.0f);
}

// The wall jet centred on the grid, in still air.
class WallJetGrid : public ::testing::Test {
 protected:
  HazardGridModel grid_ = MakeGrid();
  WallJet jet_;
};

TEST_F(WallJetGrid, IndexFallsWithDistanceOutsideTheImpingementRegion) {
  const HazardGridState s = EvaluateGrid(grid_, FlowAt(grid_.field_points(), jet_));
  // Not vacuous: the grid sees every index, from severe near r0 to none far out.
  for (int i = 0; i < 4; ++i) EXPECT_GT(s.cells_per_index[i], 0) << i;
  struct Cell {
    double r;
    float force;
    int index;
  };
  std::vector<Cell> cells;
  for (int iy = 0; iy < grid_.ny(); ++iy) {
    for (int ix = 0; ix < grid_.nx(); ++ix) {
      const Eigen::Vector3d c = grid_.CellCentre(ix, iy);
      const double r = std::sqrt(c.x() * c.x() + c.y() * c.y());
      const int cell = grid_.CellIndex(ix, iy);
      if (r >= jet_.r0) cells.push_back({r, s.force_n[cell], s.index[cell]});
    }
  }
  std::sort(cells.begin(), cells.end(), [](const Cell& a, const Cell& b) { return a.r < b.r; });
  // Cell centres are half-integers, so distinct r^2 differ by at least 1 and
  // distinct r by at least 1 / (2 r_max) = 1/85 m: with u_r ~ r^-1.1 the forces
  // differ by >= 6e-4 relative, far beyond round-off, so the order is strict.
  for (size_t i = 1; i < cells.size(); ++i) {
    if (cells[i].r == cells[i - 1].r) continue;  // Same distance: no order to check.
    EXPECT_LT(cells[i].force, cells[i - 1].force) << "r = " << cells[i].r;
    EXPECT_LE(cells[i].index, cells[i - 1].index) << "r = " << cells[i].r;
  }
  // Inside the impingement region the flow turns vertical: the centre cells are
  // calmer than the ring at r0 (the real rotorwash's downwash core).
  const int centre_cell = grid_.CellIndex(30, 30);
  EXPECT_LT(s.force_n[centre_cell], s.max_force_n);
  EXPECT_LT(s.index[centre_cell], 3);
}

TEST_F(WallJetGrid, SymmetricUnderMirrorsBitForBit) {
  const HazardGridState s = EvaluateGrid(grid_, FlowAt(grid_.field_points(), jet_));
  // With the centre at the site origin, mirrored cells have coordinates of
  // opposite sign bit for bit (CellCentre), the synthetic flow flips exactly,
  // and |U_h|^2 ignores signs and commutes: the forces are bitwise equal. (The
  // x <-> y swap relies on a*a + b*b not being contracted into an FMA, which
  // GCC does not do in ISO mode: CMAKE_CXX_EXTENSIONS is OFF.)
  const int nx = grid_.nx();
  const int ny = grid_.ny();
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      const float f = s.force_n[grid_.CellIndex(ix, iy)];
      ASSERT_EQ(f, s.force_n[grid_.CellIndex(nx - 1 - ix, iy)]) << ix << "," << iy;  // x -> -x
      ASSERT_EQ(f, s.force_n[grid_.CellIndex(ix, ny - 1 - iy)]) << ix << "," << iy;  // y -> -y
      ASSERT_EQ(f, s.force_n[grid_.CellIndex(iy, ix)]) << ix << "," << iy;           // x <-> y
    }
  }
}

TEST(HazardGrid, SymmetricToRoundOffOffTheOrigin) {
  HazardGridSpec spec;
  spec.centre_m = Eigen::Vector2d(3.3, -1.7);
  spec.deck_height_m = 2.5;
  const HazardGridModel g = MakeGrid(spec);
  WallJet jet;
  jet.cx = 3.3;
  jet.cy = -1.7;
  jet.zg = 2.5;
  const Eigen::Matrix3Xd vel = FlowAt(g.field_points(), jet);
  const HazardGridState s = EvaluateGrid(g, vel);
  // Off the origin, x - cx is recovered with an error of an ulp or two of
  // |x| ~ 35 m (1.4e-14 m); the force varies as r^2 (inside r0) or r^-2.2, so at
  // r >= 0.7 m it moves by <= 2.2 * 1.4e-14 / 0.7 = 5e-14 relative; plus the
  // float storage (6e-8 relative, the bound that dominates).
  const double tol = 1.2e-7;
  for (int iy = 0; iy < g.ny(); ++iy) {
    for (int ix = 0; ix < g.nx(); ++ix) {
      const double f = static_cast<double>(s.force_n[g.CellIndex(ix, iy)]);
      EXPECT_NEAR(s.force_n[g.CellIndex(g.nx() - 1 - ix, iy)], f, tol * f);
      EXPECT_NEAR(s.force_n[g.CellIndex(ix, g.ny() - 1 - iy)], f, tol * f);
    }
  }
}

TEST_F(WallJetGrid, CrosswindShiftsTheForceDownwind) {
  // The force-weighted centroid of the grid (m from the centre).
  auto centroid = [this](const HazardGridState& s) {
    double sf = 0.0, sx = 0.0, sy = 0.0;
    for (int iy = 0; iy < grid_.ny(); ++iy) {
      for (int ix = 0; ix < grid_.nx(); ++ix) {
        const Eigen::Vector3d c = grid_.CellCentre(ix, iy);
        const double f = static_cast<double>(s.force_n[grid_.CellIndex(ix, iy)]);
        sf += f;
        sx += f * c.x();
        sy += f * c.y();
      }
    }
    return Eigen::Vector2d(sx / sf, sy / sf);
  };
  // Still air: centred, to the round-off of 3600 terms of ~40 N m (< 1e-9 m).
  const Eigen::Vector2d still = centroid(EvaluateGrid(grid_, FlowAt(grid_.field_points(), jet_)));
  EXPECT_NEAR(still.x(), 0.0, 1e-9);
  EXPECT_NEAR(still.y(), 0.0, 1e-9);

  // A 6 m/s wind along +x adds to the outwash downwind and opposes it upwind
  // (|u_r + V|^2 - |u_r - V|^2 = 4 u_r V): the centroid moves to +x by metres,
  // and stays on the x axis (the y -> -y mirror still holds).
  WallJet windy = jet_;
  windy.wind = Eigen::Vector3d(6.0, 0.0, 0.0);
  const HazardGridState sw = EvaluateGrid(grid_, FlowAt(grid_.field_points(), windy));
  const Eigen::Vector2d c = centroid(sw);
  EXPECT_GT(c.x(), 1.0) << c.transpose();
  EXPECT_NEAR(c.y(), 0.0, 1e-9);
  // Counting cells at index >= 1 on each side tells the same story.
  int downwind = 0, upwind = 0;
  for (int iy = 0; iy < grid_.ny(); ++iy) {
    for (int ix = 0; ix < grid_.nx(); ++ix) {
      if (sw.index[grid_.CellIndex(ix, iy)] == 0) continue;
      (grid_.CellCentre(ix, iy).x() > 0.0 ? downwind : upwind)++;
    }
  }
  EXPECT_GT(downwind, upwind);

  // The same wind along -y moves it to -y.
  windy.wind = Eigen::Vector3d(0.0, -6.0, 0.0);
  const Eigen::Vector2d cy = centroid(EvaluateGrid(grid_, FlowAt(grid_.field_points(), windy)));
  EXPECT_LT(cy.y(), -1.0) << cy.transpose();
  EXPECT_NEAR(cy.x(), 0.0, 1e-9);
}

TEST_F(WallJetGrid, DeterministicAndAllocationFree) {
  const Eigen::Matrix3Xd vel = FlowAt(grid_.field_points(), jet_);
  HazardGridState a(grid_);
  HazardGridState b(grid_);
  const float* data = a.force_n.data();
  g_allocs = 0;
  g_count_allocs = true;
  const bool ok_a = EvaluateHazardGrid(grid_, vel, kRho, &a).ok();
  const bool ok_b = EvaluateHazardGrid(grid_, vel, kRho, &b).ok();
  const bool ok_again = EvaluateHazardGrid(grid_, vel, kRho, &a).ok();
  g_count_allocs = false;
  ASSERT_TRUE(ok_a && ok_b && ok_again);
  EXPECT_EQ(g_allocs.load(), 0) << "EvaluateHazardGrid allocated";
  EXPECT_EQ(a.force_n.data(), data);
  // Same inputs, same bits.
  EXPECT_EQ(std::memcmp(a.force_n.data(), b.force_n.data(), a.force_n.size() * sizeof(float)), 0);
  EXPECT_EQ(a.index, b.index);
  // A second model built from the same spec has the same field points, bit for bit.
  const HazardGridModel again = MakeGrid();
  EXPECT_EQ(std::memcmp(again.field_points().data(), grid_.field_points().data(),
                        sizeof(double) * 3 * grid_.point_count()),
            0);

  // The per-person path does not allocate either.
  const HazardModel& h = grid_.hazard();
  Eigen::Matrix3Xd points(3, h.person_point_count());
  Eigen::Matrix3Xd pvel = Eigen::Matrix3Xd::Constant(3, h.person_point_count(), 3.0);
  PersonHazardResult r;
  g_allocs = 0;
  g_count_allocs = true;
  h.PersonPoints(Eigen::Vector3d(1.0, 2.0, 0.0), points);
  const bool ok_p = h.EvaluatePerson(pvel, kRho, 0.5, &r).ok();
  g_count_allocs = false;
  EXPECT_TRUE(ok_p);
  EXPECT_EQ(g_allocs.load(), 0) << "PersonPoints/EvaluatePerson allocated";
  // The counter does see allocations (the test can fail).
  g_allocs = 0;
  g_count_allocs = true;
  HazardGridState c(grid_);
  g_count_allocs = false;
  EXPECT_GT(g_allocs.load(), 0);
}

TEST_F(WallJetGrid, NonFiniteFlowIsCountedAndConservative) {
  Eigen::Matrix3Xd vel = FlowAt(grid_.field_points(), jet_);
  const int bad_cell = grid_.CellIndex(5, 9);
  vel(1, grid_.PointIndex(bad_cell, 2)) = std::numeric_limits<double>::quiet_NaN();
  const HazardGridState s = EvaluateGrid(grid_, vel);
  EXPECT_EQ(s.nonfinite_cells, 1);
  EXPECT_TRUE(std::isnan(s.force_n[bad_cell]));
  EXPECT_EQ(s.index[bad_cell], 3);
  // The rest of the frame goes on: the mirrored cell is normal.
  const int mirror = grid_.CellIndex(grid_.nx() - 1 - 5, 9);
  EXPECT_TRUE(std::isfinite(s.force_n[mirror]));
  EXPECT_LT(s.index[mirror], 3);
  EXPECT_TRUE(std::isfinite(s.max_force_n));
}

TEST(HazardGrid, EvaluateRejectsBadInputAndLeavesTheState) {
  const HazardGridModel g = MakeGrid();
  HazardGridState s(g);
  s.force_n[3] = 42.0f;
  Eigen::Matrix3Xd vel = Eigen::Matrix3Xd::Zero(3, g.point_count() - 1);
  Status status = EvaluateHazardGrid(g, vel, kRho, &s);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("21599"), std::string::npos) << status.message();
  vel = Eigen::Matrix3Xd::Zero(3, g.point_count());
  status = EvaluateHazardGrid(g, vel, -1.0, &s);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("air density"), std::string::npos) << status.message();
  EXPECT_FALSE(EvaluateHazardGrid(g, vel, std::numeric_limits<double>::infinity(), &s).ok());
  HazardGridSpec small;
  small.extent_x_m = 10.0;
  const HazardGridModel other = MakeGrid(small);
  HazardGridState wrong(other);
  status = EvaluateHazardGrid(g, vel, kRho, &wrong);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("another grid"), std::string::npos) << status.message();
  EXPECT_EQ(s.force_n[3], 42.0f);
  EXPECT_TRUE(EvaluateHazardGrid(g, vel, kRho, &s).ok());
  EXPECT_EQ(s.force_n[3], 0.0f);
}

// ------------------------------------------------------------------ validation

// Returns the error of Create for a modified default person.
template <typename Edit>
std::string PersonError(Edit edit) {
  PersonModel p;
  edit(p);
  const Result<HazardModel> m = HazardModel::Create(p, HazardThresholds{});
  EXPECT_FALSE(m.ok());
  EXPECT_EQ(m.message(), ValidatePersonModel(p).message());
  return m.message();
}

TEST(Validation, PersonModel) {
  auto has = [](const std::string& s, const char* what) { return s.find(what) != std::string::npos; };
  EXPECT_TRUE(has(PersonError([](PersonModel& p) { p.height_m = 0.0; }), "height_m"));
  EXPECT_TRUE(has(PersonError([](PersonModel& p) { p.mass_kg = -77.0; }), "mass_kg"));
  EXPECT_TRUE(has(PersonError([](PersonModel& p) { p.drag_coefficient = std::nan(""); }), "drag_coefficient"));
  EXPECT_TRUE(has(PersonError([](PersonModel& p) { p.stance_half_width_m = 0.0; }), "stance_half_width_m"));
  EXPECT_TRUE(has(PersonError([](PersonModel& p) { p.station_count = 0; }), "stations"));
  EXPECT_TRUE(has(PersonError([](PersonModel& p) { p.station_count = kMaxPersonStations + 1; }), "stations"));
  EXPECT_TRUE(has(PersonError([](PersonModel& p) { p.width_profile.clear(); }), "width_profile"));
  EXPECT_TRUE(has(PersonError([](PersonModel& p) { p.width_profile[1].top_m = 0.8; }), "width_profile[1].top_m"));
  EXPECT_TRUE(has(PersonError([](PersonModel& p) { p.width_profile[2].width_m = 0.0; }), "width_profile[2].width_m"));
  EXPECT_TRUE(has(PersonError([](PersonModel& p) { p.height_m = 1.9; }), "must equal person.height_m"));
  EXPECT_TRUE(has(PersonError([](PersonModel& p) { p.width_profile[2].top_m = 1.7; }), "must equal person.height_m"));
  // Valid variations are accepted.
  PersonModel p;
  p.station_count = kMaxPersonStations;
  p.width_profile = {{1.8, 0.35}};
  EXPECT_TRUE(ValidatePersonModel(p).ok());
}

TEST(Validation, Thresholds) {
  auto error_of = [](const HazardThresholds& t) {
    const Status status = ValidateHazardThresholds(t);
    EXPECT_FALSE(status.ok());
    return status.message();
  };
  EXPECT_TRUE(ValidateHazardThresholds(HazardThresholds{}).ok());
  EXPECT_NE(error_of(HazardThresholds{{0.0, 133.0, 267.0}}).find("thresholds_n[0]"), std::string::npos);
  EXPECT_NE(error_of(HazardThresholds{{67.0, 67.0, 267.0}}).find("strictly increasing"), std::string::npos);
  EXPECT_NE(error_of(HazardThresholds{{67.0, 300.0, 267.0}}).find("strictly increasing"), std::string::npos);
  EXPECT_NE(error_of(HazardThresholds{{67.0, 133.0, std::nan("")}}).find("thresholds_n[2]"), std::string::npos);
  const Result<HazardModel> m = HazardModel::Create(PersonModel{}, HazardThresholds{{67.0, 60.0, 267.0}});
  EXPECT_FALSE(m.ok());
  EXPECT_NE(m.message().find("strictly increasing"), std::string::npos) << m.message();
}

TEST(Validation, GridSpec) {
  auto error_of = [](auto edit) {
    HazardGridSpec s;
    edit(s);
    const Result<HazardGridModel> m = HazardGridModel::Create(s, PersonModel{}, HazardThresholds{});
    EXPECT_FALSE(m.ok());
    EXPECT_EQ(m.message(), ValidateHazardGridSpec(s).message());
    return m.message();
  };
  auto has = [](const std::string& s, const char* what) { return s.find(what) != std::string::npos; };
  EXPECT_TRUE(has(error_of([](HazardGridSpec& s) { s.cell_size_m = 0.0; }), "cell_size_m"));
  EXPECT_TRUE(has(error_of([](HazardGridSpec& s) { s.cell_size_m = -1.0; }), "cell_size_m"));
  EXPECT_TRUE(has(error_of([](HazardGridSpec& s) { s.extent_x_m = 0.0; }), "extent_x_m"));
  EXPECT_TRUE(has(error_of([](HazardGridSpec& s) { s.extent_y_m = std::nan(""); }), "extent_y_m"));
  EXPECT_TRUE(has(error_of([](HazardGridSpec& s) { s.cell_size_m = 0.7; }), "whole number"));
  EXPECT_TRUE(has(error_of([](HazardGridSpec& s) { s.cell_size_m = 100.0; }), "whole number"));
  EXPECT_TRUE(has(error_of([](HazardGridSpec& s) { s.centre_m.x() = std::numeric_limits<double>::infinity(); }),
                  "centre"));
  EXPECT_TRUE(has(error_of([](HazardGridSpec& s) { s.deck_height_m = std::nan(""); }), "deck_height_m"));
  EXPECT_TRUE(has(error_of([](HazardGridSpec& s) {
                    s.extent_x_m = 2000.0;
                    s.extent_y_m = 2000.0;
                  }),
                  "limit"));
  // A bad person through the grid's Create names the person field.
  PersonModel p;
  p.mass_kg = 0.0;
  const Result<HazardGridModel> bad_person = HazardGridModel::Create(HazardGridSpec{}, p, HazardThresholds{});
  EXPECT_FALSE(bad_person.ok());
  EXPECT_NE(bad_person.message().find("mass_kg"), std::string::npos) << bad_person.message();
  // Non-default but valid grids.
  HazardGridSpec s;
  s.extent_x_m = 30.0;
  s.extent_y_m = 1.5;
  s.cell_size_m = 0.5;
  EXPECT_TRUE(ValidateHazardGridSpec(s).ok());
  const HazardGridModel g = MakeGrid(s);
  EXPECT_EQ(g.nx(), 60);
  EXPECT_EQ(g.ny(), 3);
}

}  // namespace
}  // namespace rw::core
