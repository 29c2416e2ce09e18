// Tests of the blended Newtonian-flow coefficients and the coefficient table.
#include "rw/core/aero_coefficients.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

namespace rw::core {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
// Pure arithmetic on O(1) numbers: agreement to round-off.
constexpr double kRoundOff = 1e-12;

TEST(NewtonianBlend, DefaultsAreValidAndIdealNewtonian) {
  NewtonianBlendModel m;
  const Status status = ValidateNewtonianBlend(m);
  EXPECT_TRUE(status.ok()) << status.message();
  // PHYSICS.md: ideal Newtonian flow, normal force coefficient 2 sin^2 a.
  EXPECT_EQ(m.k1, 2.0);
  EXPECT_EQ(m.k2, 2.0);
}

TEST(NewtonianBlend, RejectsBadParametersNamingTheField) {
  Status status = Status::Ok();
  NewtonianBlendModel m;
  m.k2 = -1.0;
  status = ValidateNewtonianBlend(m);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("k2"), std::string::npos) << status.message();
  m = NewtonianBlendModel{};
  m.cd0 = std::nan("");
  status = ValidateNewtonianBlend(m);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("cd0"), std::string::npos) << status.message();
  m = NewtonianBlendModel{};
  m.blend_start_rad = m.blend_end_rad;
  status = ValidateNewtonianBlend(m);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("blend"), std::string::npos) << status.message();
}

TEST(NewtonianBlend, PureNewtonianAboveTheBlend) {
  NewtonianBlendModel m;
  m.k1 = 1.7;
  m.k2 = 2.3;
  m.cd0 = 0.05;
  for (double a_deg : {60.0, 70.0, 80.0, 90.0, 100.0, 115.0, -75.0, -110.0}) {
    const double a = a_deg * kDeg;
    const double s = std::sin(a), c = std::cos(a);
    const AeroCoefficients k = PlateCoefficients(m, a);
    // The reference design's form, c_l = K1 sin^2 a cos a, c_d = K2 sin^3 a,
    // plus the skin-friction term cd0 cos^2 a that fades at normal incidence.
    EXPECT_NEAR(k.cl, m.k1 * s * std::abs(s) * c, kRoundOff) << a_deg;
    EXPECT_NEAR(k.cd, m.k2 * std::pow(std::abs(s), 3) + m.cd0 * c * c, kRoundOff) << a_deg;
  }
  // Normal incidence: drag K2, no lift.
  EXPECT_NEAR(PlateCoefficients(m, 90 * kDeg).cd, m.k2, kRoundOff);
  EXPECT_NEAR(PlateCoefficients(m, 90 * kDeg).cl, 0.0, kRoundOff);
}

TEST(NewtonianBlend, SmallAngleDataBelowTheBlend) {
  NewtonianBlendModel m;
  m.cd0 = 0.03;
  // Zero incidence: only the zero-incidence drag.
  EXPECT_NEAR(PlateCoefficients(m, 0.0).cd, m.cd0, kRoundOff);
  EXPECT_NEAR(PlateCoefficients(m, 0.0).cl, 0.0, kRoundOff);
  // Slender-body lift slope: dc_l/da = slope at a -> 0; the central
  // difference over +-1e-4 rad has truncation error O(slope * h^2).
  const double h = 1e-4;
  const double slope = (PlateCoefficients(m, h).cl - PlateCoefficients(m, -h).cl) / (2 * h);
  EXPECT_NEAR(slope, m.slender_lift_slope, 1e-6);
  // Below blend_start the small-angle model is exact.
  const double a = 10 * kDeg;
  const double s = std::sin(a), c = std::cos(a);
  EXPECT_NEAR(PlateCoefficients(m, a).cl, m.slender_lift_slope * s * c, kRoundOff);
  EXPECT_NEAR(PlateCoefficients(m, a).cd, m.cd0 * c * c + m.slender_lift_slope * s * s * c,
              kRoundOff);
}

TEST(NewtonianBlend, SymmetriesOfAFlatPlate) {
  NewtonianBlendModel m;
  for (double a_deg = -180.0; a_deg <= 180.0; a_deg += 7.5) {
    const double a = a_deg * kDeg;
    const AeroCoefficients k = PlateCoefficients(m, a);
    const AeroCoefficients km = PlateCoefficients(m, -a);
    // Lift odd, drag even in alpha.
    EXPECT_NEAR(k.cl, -km.cl, kRoundOff) << a_deg;
    EXPECT_NEAR(k.cd, km.cd, kRoundOff) << a_deg;
    // A symmetric plate seen from behind (a -> pi - a): same drag, lift
    // mirrored.
    const AeroCoefficients kb = PlateCoefficients(m, kPi - a);
    EXPECT_NEAR(k.cd, kb.cd, kRoundOff) << a_deg;
    EXPECT_NEAR(k.cl, -kb.cl, kRoundOff) << a_deg;
    EXPECT_GE(k.cd, 0.0);
  }
}

TEST(NewtonianBlend, ContinuousAcrossTheWholeRange) {
  NewtonianBlendModel m;
  // Coefficients are O(1) with slopes of at most a few per rad (largest: the
  // slender-body lift slope 2 plus the smoothstep's 1.5 / 45 deg times the
  // model difference of < 1), so a step of 1e-4 rad may change them by
  // < 1e-3; a jump in the blend would be O(0.1).
  const double h = 1e-4;
  for (double a = -kPi; a < kPi; a += h) {
    const AeroCoefficients k0 = PlateCoefficients(m, a);
    const AeroCoefficients k1 = PlateCoefficients(m, a + h);
    ASSERT_LT(std::abs(k1.cl - k0.cl), 1e-3) << a / kDeg;
    ASSERT_LT(std::abs(k1.cd - k0.cd), 1e-3) << a / kDeg;
  }
}

TEST(NewtonianBlend, BlendWeight) {
  NewtonianBlendModel m;
  EXPECT_EQ(NewtonianBlendWeight(m, 0.0), 0.0);
  EXPECT_EQ(NewtonianBlendWeight(m, m.blend_start_rad), 0.0);
  EXPECT_EQ(NewtonianBlendWeight(m, m.blend_end_rad), 1.0);
  EXPECT_EQ(NewtonianBlendWeight(m, kPi / 2), 1.0);
  // Smoothstep midpoint.
  EXPECT_NEAR(NewtonianBlendWeight(m, 0.5 * (m.blend_start_rad + m.blend_end_rad)), 0.5,
              kRoundOff);
}

TEST(FacePanel, WindwardIsPlateLeewardIsFriction) {
  NewtonianBlendModel m;
  m.cd0 = 0.04;
  for (double i_deg : {5.0, 30.0, 60.0, 90.0}) {
    const AeroCoefficients f = FacePanelCoefficients(m, i_deg * kDeg);
    const AeroCoefficients p = PlateCoefficients(m, i_deg * kDeg);
    EXPECT_EQ(f.cl, p.cl);
    EXPECT_EQ(f.cd, p.cd);
  }
  for (double i_deg : {-5.0, -30.0, -90.0}) {
    const double c = std::cos(i_deg * kDeg);
    const AeroCoefficients f = FacePanelCoefficients(m, i_deg * kDeg);
    EXPECT_EQ(f.cl, 0.0);
    EXPECT_NEAR(f.cd, m.cd0 * c * c, kRoundOff);
  }
  // Continuous through grazing flow.
  EXPECT_NEAR(FacePanelCoefficients(m, 1e-9).cd, FacePanelCoefficients(m, -1e-9).cd, 1e-9);
}

TEST(CrossFlowCylinder, NewtonianIntegralOverTheCircumference) {
  NewtonianBlendModel m;
  m.cd0 = 0.0;
  // Independent check of the 2/3 factor: integrate the Newtonian pressure
  // K2 cos^2(theta) times its drag component cos(theta) over the windward
  // half circle, per unit diameter: (1/2) int cos^3 = 2/3. Midpoint rule with
  // 20000 intervals: error O(1e-9).
  const int n = 20000;
  double integral = 0.0;
  for (int i = 0; i < n; ++i) {
    const double th = -kPi / 2 + (i + 0.5) * kPi / n;
    integral += m.k2 * std::pow(std::cos(th), 3) * 0.5 * (kPi / n);
  }
  EXPECT_NEAR(CrossFlowCylinderCoefficients(m, kPi / 2).cd, integral, 1e-8);
  EXPECT_NEAR(CrossFlowCylinderCoefficients(m, kPi / 2).cl, 0.0, kRoundOff);
  // Cross-flow principle: normal force ~ sin^2 phi, resolved.
  const double phi = 35 * kDeg;
  const double cn = (2.0 / 3.0) * m.k2 * std::pow(std::sin(phi), 2);
  EXPECT_NEAR(CrossFlowCylinderCoefficients(m, phi).cd, cn * std::sin(phi), kRoundOff);
  // Axial flow: friction only.
  m.cd0 = 0.02;
  EXPECT_NEAR(CrossFlowCylinderCoefficients(m, 0.0).cd, 0.02, kRoundOff);
  // Friction alone (no pressure terms) at 35 deg: a force of cd0 cos^2 phi
  // along the axis, i.e. at phi from the wind on the side opposite to the
  // normal-force lift: (cd, -cl) = cd0 cos^2 phi (cos phi, sin phi).
  m.k1 = 0.0;
  m.k2 = 0.0;
  const AeroCoefficients f = CrossFlowCylinderCoefficients(m, phi);
  EXPECT_NEAR(std::hypot(f.cd, f.cl), 0.02 * std::pow(std::cos(phi), 2), kRoundOff);
  EXPECT_NEAR(std::atan2(-f.cl, f.cd), phi, 1e-12);
  // The same beyond 90 deg (the axis pointing against the wind's axial part).
  const AeroCoefficients g = CrossFlowCylinderCoefficients(m, kPi - phi);
  EXPECT_NEAR(g.cd, f.cd, kRoundOff);
  EXPECT_NEAR(g.cl, f.cl, kRoundOff);
}

AeroTable SmallTable() {
  AeroTable t;
  t.alpha_rad = {-kPi, 0.0, kPi};
  t.beta_rad = {-kPi / 2, 0.0, kPi / 2};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      t.cl.push_back(i + 10.0 * j);
      t.cd.push_back(1.0 + i);
      t.cm.push_back(-j);
    }
  }
  return t;
}

TEST(AeroTable, InterpolatesBilinearly) {
  const AeroTable t = SmallTable();
  const Status status = ValidateAeroTable(t);
  ASSERT_TRUE(status.ok()) << status.message();
  // Exact at the nodes.
  EXPECT_NEAR(InterpolateAeroTable(t, 0.0, 0.0).cl, 1.0 + 10.0, kRoundOff);
  EXPECT_NEAR(InterpolateAeroTable(t, kPi, kPi / 2).cl, 2.0 + 20.0, kRoundOff);
  // The table is linear in both indices, so bilinear interpolation is exact
  // everywhere: cl = i + 10 j with i = 1 + a/pi, j = 1 + b/(pi/2).
  for (double a : {-2.5, -0.3, 0.7, 3.0}) {
    for (double b : {-1.2, 0.0, 0.4, 1.5}) {
      const AeroCoefficients k = InterpolateAeroTable(t, a, b);
      EXPECT_NEAR(k.cl, (1 + a / kPi) + 10 * (1 + b / (kPi / 2)), 1e-9);
      EXPECT_NEAR(k.cd, 2 + a / kPi, 1e-9);
      EXPECT_NEAR(k.cm, -(1 + b / (kPi / 2)), 1e-9);
    }
  }
  // Alpha is periodic.
  EXPECT_NEAR(InterpolateAeroTable(t, 0.5 + 2 * kPi, 0.1).cl, InterpolateAeroTable(t, 0.5, 0.1).cl,
              1e-9);
}

TEST(AeroTable, SingleBetaColumn) {
  AeroTable t;
  t.alpha_rad = {-kPi, kPi};
  t.beta_rad = {0.0};
  t.cl = {0.0, 0.0};
  t.cd = {1.0, 3.0};
  t.cm = {0.0, 0.0};
  const Status status = ValidateAeroTable(t);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_NEAR(InterpolateAeroTable(t, 0.0, 1.0).cd, 2.0, kRoundOff);
}

TEST(AeroTable, RejectsIncompleteTables) {
  Status status = Status::Ok();
  AeroTable t = SmallTable();
  t.alpha_rad = {-kPi, 0.0, 3.0};
  status = ValidateAeroTable(t);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("alpha"), std::string::npos) << status.message();
  t = SmallTable();
  t.beta_rad = {-1.0, 0.0, 1.0};
  status = ValidateAeroTable(t);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("beta"), std::string::npos) << status.message();
  t = SmallTable();
  t.cd.pop_back();
  status = ValidateAeroTable(t);
  EXPECT_FALSE(status.ok());
  t = SmallTable();
  t.cd[3] = -0.1;
  status = ValidateAeroTable(t);
  EXPECT_FALSE(status.ok());
  t = SmallTable();
  t.cm[2] = std::nan("");
  status = ValidateAeroTable(t);
  EXPECT_FALSE(status.ok());
  t = SmallTable();
  std::swap(t.alpha_rad[0], t.alpha_rad[1]);
  status = ValidateAeroTable(t);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("increasing"), std::string::npos) << status.message();
}

}  // namespace
}  // namespace rw::core

namespace rw::core {
namespace {

TEST(SeparatedFlow, SuctionOnGrazingAndLeewardFacesOnly) {
  const NewtonianBlendModel m;
  const Status status = ValidateNewtonianBlend(m);
  ASSERT_TRUE(status.ok()) << status.message();
  // Grazing: the full separated-flow coefficient.
  EXPECT_EQ(SeparatedPressureCoefficient(m, 0.0), m.cp_separated);
  // Base (leeward, -90 deg): cp_base; in between the cos^2 / sin^2 mix.
  EXPECT_NEAR(SeparatedPressureCoefficient(m, -90 * kDeg), m.cp_base, kRoundOff);
  const double s = std::sin(-30 * kDeg), c = std::cos(-30 * kDeg);
  EXPECT_NEAR(SeparatedPressureCoefficient(m, -30 * kDeg),
              m.cp_separated * c * c + m.cp_base * s * s, kRoundOff);
  // Windward: fades to 0 at suction_fade and stays 0 where Newtonian flow holds.
  EXPECT_EQ(SeparatedPressureCoefficient(m, m.suction_fade_rad), 0.0);
  EXPECT_EQ(SeparatedPressureCoefficient(m, 60 * kDeg), 0.0);
  EXPECT_NEAR(SeparatedPressureCoefficient(m, 0.5 * m.suction_fade_rad), 0.5 * m.cp_separated,
              kRoundOff);
  // Continuous through grazing (the fade starts with zero slope).
  EXPECT_NEAR(SeparatedPressureCoefficient(m, 1e-9), SeparatedPressureCoefficient(m, -1e-9), 1e-9);
}

TEST(SeparatedFlow, SharpEdgedFaceAddsTheSuctionOnTheNormal) {
  const NewtonianBlendModel m;
  for (double i_deg : {-90.0, -45.0, -10.0, 0.0, 5.0, 10.0, 30.0, 75.0, 90.0}) {
    const double iota = i_deg * kDeg;
    const AeroCoefficients base = FacePanelCoefficients(m, iota);
    const AeroCoefficients f = SharpEdgedFaceCoefficients(m, iota);
    const double cp = SeparatedPressureCoefficient(m, iota);
    EXPECT_NEAR(f.cd, base.cd + cp * std::sin(iota), kRoundOff) << i_deg;
    EXPECT_NEAR(f.cl, base.cl + cp * std::cos(iota), kRoundOff) << i_deg;
  }
  // A roof in grazing flow: lift coefficient cp (< 0: away from the face,
  // i.e. up), drag only the skin friction.
  EXPECT_NEAR(SharpEdgedFaceCoefficients(m, 0.0).cl, m.cp_separated, kRoundOff);
  EXPECT_NEAR(SharpEdgedFaceCoefficients(m, 0.0).cd, m.cd0, kRoundOff);
  // Normal to the wind it is the Newtonian face exactly.
  EXPECT_EQ(SharpEdgedFaceCoefficients(m, 90 * kDeg).cd, FacePanelCoefficients(m, 90 * kDeg).cd);
}

TEST(SeparatedFlow, RejectsPositiveOrNonFiniteSuction) {
  Status status = Status::Ok();
  NewtonianBlendModel m;
  m.cp_separated = 0.2;
  status = ValidateNewtonianBlend(m);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("cp_separated"), std::string::npos) << status.message();
  m = NewtonianBlendModel{};
  m.cp_base = std::nan("");
  status = ValidateNewtonianBlend(m);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("cp_base"), std::string::npos) << status.message();
  m = NewtonianBlendModel{};
  m.suction_fade_rad = 0.0;
  status = ValidateNewtonianBlend(m);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("suction_fade_rad"), std::string::npos) << status.message();
}

}  // namespace
}  // namespace rw::core
