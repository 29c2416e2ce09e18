// Aerodynamic loads on ODE bodies: drag laws, terminal velocity, moments from
// non-uniform flow, the tabulated option, and one flow batch per frame.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "rw/core/aero_coefficients.h"
#include "rw/core/flow_field.h"
#include "rw/physics/world.h"
#include "test_flows.h"
#include "test_world.h"

namespace rw::physics {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kFrame = 1.0 / 17.19;  // UH-60A blade passage (s).
constexpr double kRho = 1.225;
// Added mass coefficient of the world's rigid bodies (the default): a body
// of volume V accelerates as if it had m + kCa rho V of inertia.
const double kCa = WorldParams{}.added_mass_coefficient;

std::unique_ptr<World> MakeWorld(double gravity) {
  WorldParams p;
  p.gravity_m_s2 = gravity;
  p.ground.deck_height_m = -1000.0;  // Out of the way.
  return testing::MakeWorld(p);
}

// C_D A of a sphere (m^2) under the panel model, by direct quadrature of the
// face coefficients over the continuous surface (independent of the world's
// 12 x 24 panel layout): for the surface element at angle theta from the
// upstream stagnation point the incidence is pi/2 - theta; lift acts across
// the wind and cancels by symmetry, so only c_d contributes.
double SphereDragArea(double r, const core::NewtonianBlendModel& m) {
  const int n = 200000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double th = (i + 0.5) * kPi / n;
    const double cd = core::FacePanelCoefficients(m, kPi / 2 - th).cd;
    sum += cd * 2.0 * kPi * r * r * std::sin(th) * (kPi / n);
  }
  return sum;
}

TEST(AeroLoads, SphereApproachesTheWindWithItsDragTimeConstant) {
  auto world = MakeWorld(0.0);
  const double r = 0.1, u = 10.0, tau = 1.0;
  core::NewtonianBlendModel model;  // The ObjectSpec aero defaults.
  const double cda = SphereDragArea(r, model);
  // Check of the quadrature: pure Newtonian flow on a sphere gives
  // c_d = K2 / 2 on pi r^2 (int_0^{pi/2} 2 cos^3 sin = 1/2); 200000 midpoint
  // intervals leave an error far below 1e-4.
  core::NewtonianBlendModel pure;
  pure.cd0 = 0.0;
  pure.blend_start_rad = 0.0;
  pure.blend_end_rad = 1e-9;
  EXPECT_NEAR(SphereDragArea(r, pure) / (kPi * r * r), pure.k2 / 2.0, 1e-4);
  // The small-angle blend adds the slender-body term near the shadow
  // boundary (about +14 %) and skin friction.
  EXPECT_GT(cda / (kPi * r * r), 1.0);
  EXPECT_LT(cda / (kPi * r * r), 1.2);
  // Quadratic drag (m + m_a) dv/dt = 0.5 rho CdA (U - v)^2 (m_a = C_a rho
  // V, the added mass): the slip decays as (U - v) / U = 1 / (1 + t / tau),
  // tau = 2 (m + m_a) / (rho CdA U).
  ObjectSpec s;
  s.object_id = "sphere";
  s.shape = ShapeKind::kSphere;
  s.dimensions = {r, 0, 0};
  s.mass_kg = tau * kRho * cda * u / 2.0 - kCa * kRho * 4.0 / 3.0 * kPi * r * r * r;
  s.initial_position = {0, 0, 10};
  ObjectHandle h = testing::AddOrFail(*world, s);
  ASSERT_TRUE(h.valid());
  core::UniformFlow wind({u, 0, 0});
  ObjectPose pose;
  for (double t_check : {1.0 * tau, 3.0 * tau}) {
    while (world->time_s() + 0.5 * kFrame < t_check) world->Step(wind, kFrame);
    ASSERT_TRUE(world->Pose(h, &pose));
    const double t = world->time_s();
    const double slip = (u - pose.velocity.x()) / u;
    const double expected = 1.0 / (1.0 + t / tau);
    // Tolerance 2 % of the slip: the 12 x 24 midpoint panels integrate C_D A
    // to about 0.5 % (error ~ (15 deg)^2 / 24 of a smooth integrand), and the
    // explicit drag over a 4.8 ms sub-step errs by O(h / tau) = 0.5 %.
    EXPECT_NEAR(slip, expected, 0.02 * expected) << "t = " << t;
    // No side force on a sphere in a uniform wind (symmetric panels): the
    // lateral velocity stays at round-off relative to the wind.
    EXPECT_LT(std::abs(pose.velocity.y()) + std::abs(pose.velocity.z()), 1e-6 * u);
  }
}

TEST(AeroLoads, FallingBoxReachesTerminalVelocity) {
  auto world = MakeWorld(9.80665);
  const double a = 0.4, m = 5.0;
  core::NewtonianBlendModel model;
  // Face down in the relative wind: the bottom face at normal incidence
  // (c_d = K2), the four side faces in grazing flow (skin friction cd0), the
  // top face in the Newtonian shadow: C_D A = (K2 + 4 cd0) a^2 exactly.
  const double cda = (model.k2 + 4.0 * model.cd0) * a * a;
  // Buoyancy (Archimedes, 1.6 % of the weight here) lowers the effective
  // gravity to g' = g (1 - rho a^3 / m).
  const double g = 9.80665 * (1.0 - kRho * a * a * a / m);
  const double vt = std::sqrt(2.0 * m * g / (kRho * cda));
  // The added mass slows the approach, not the terminal velocity: the
  // initial acceleration is m g' / (m + C_a rho V).
  const double g_start = m * g / (m + kCa * kRho * a * a * a);
  ObjectSpec s;
  s.object_id = "box";
  s.shape = ShapeKind::kBox;
  s.dimensions = {a, a, a};
  s.mass_kg = m;
  s.initial_position = {0, 0, 0};
  ObjectHandle h = testing::AddOrFail(*world, s);
  ASSERT_TRUE(h.valid());
  core::UniformFlow still({0, 0, 0});
  ObjectPose pose;
  // Quadratic drag from rest: v(t) = Vt tanh(g_start t / Vt).
  for (double t_check : {vt / g, 5.0 * vt / g}) {
    while (world->time_s() + 0.5 * kFrame < t_check) world->Step(still, kFrame);
    ASSERT_TRUE(world->Pose(h, &pose));
    const double t = world->time_s();
    const double expected = vt * std::tanh(g_start * t / vt);
    // 1.5 %: explicit drag over 4.8 ms sub-steps errs by O(h g / Vt) = 0.3 %;
    // the face coefficients are exact for a flat face.
    EXPECT_NEAR(-pose.velocity.z(), expected, 0.015 * expected) << "t = " << t;
  }
  // Falling straight: no lateral force on a symmetric box face down.
  EXPECT_LT(pose.position.head<2>().norm(), 1e-6);
}

TEST(AeroLoads, BuoyancyIsTheWeightOfTheDisplacedAir) {
  // Still air, far from the ground: a body's only loads are its weight and
  // the buoyancy rho g V (the hydrostatic pressure that the panel loads,
  // referred to one static pressure, leave out). A box of mass rho V floats;
  // one of 2 rho V starts to fall at (m - rho V) g / (m + C_a rho V) =
  // g / (2 + C_a) (the added mass has inertia, no weight; g / 2 without
  // it): after one frame it moves at 0.23 m/s, where its drag (q C_D A =
  // 0.016 N) is 1.1 % of the net 1.5 N, growing from 0, so the velocity is
  // < 1 % low; tolerance 3 %. A sphere of 2 rho V likewise (drag < 1 % of
  // the net force at the end).
  // Without the buoyancy both would fall at g: 100 % off.
  const double g = 9.80665;
  auto world = MakeWorld(g);
  const double a = 0.5, volume = a * a * a;
  const double r = 0.3, sphere_volume = 4.0 / 3.0 * kPi * r * r * r;
  ObjectSpec floating;
  floating.object_id = "floating";
  floating.dimensions = {a, a, a};
  floating.mass_kg = kRho * volume;
  ObjectSpec sinking = floating;
  sinking.object_id = "sinking";
  sinking.mass_kg = 2.0 * kRho * volume;
  sinking.initial_position = {10, 0, 0};
  ObjectSpec ball;
  ball.object_id = "ball";
  ball.shape = ShapeKind::kSphere;
  ball.dimensions = {r, 0, 0};
  ball.mass_kg = 2.0 * kRho * sphere_volume;
  ball.initial_position = {-10, 0, 0};
  // A cylinder (radius 0.2, length 1.0: V = pi r^2 l) and a capsule (radius
  // 0.2, overall length 1.0: a 0.6 m cylinder plus a sphere) of mass rho V
  // float too: each shape's volume formula is checked by its exact balance.
  ObjectSpec drum;
  drum.object_id = "drum";
  drum.shape = ShapeKind::kCylinder;
  drum.dimensions = {0.2, 0, 1.0};
  drum.mass_kg = kRho * kPi * 0.04 * 1.0;
  drum.initial_position = {0, 10, 0};
  ObjectSpec pill = drum;
  pill.object_id = "pill";
  pill.shape = ShapeKind::kCapsule;
  pill.mass_kg = kRho * (kPi * 0.04 * 0.6 + 4.0 / 3.0 * kPi * 0.008);
  pill.initial_position = {0, -10, 0};
  const ObjectHandle hf = testing::AddOrFail(*world, floating);
  const ObjectHandle hs = testing::AddOrFail(*world, sinking);
  const ObjectHandle hb = testing::AddOrFail(*world, ball);
  const ObjectHandle hd = testing::AddOrFail(*world, drum);
  const ObjectHandle hp = testing::AddOrFail(*world, pill);
  ASSERT_TRUE(hf.valid() && hs.valid() && hb.valid() && hd.valid() && hp.valid());
  core::UniformFlow still({0, 0, 0});
  world->Step(still, kFrame);
  ObjectPose p;
  const double a_fall = g / (2.0 + kCa);
  world->Pose(hs, &p);
  EXPECT_NEAR(p.velocity.z(), -a_fall * kFrame, 0.03 * a_fall * kFrame);
  world->Pose(hb, &p);
  EXPECT_NEAR(p.velocity.z(), -a_fall * kFrame, 0.03 * a_fall * kFrame);
  // Neutrally buoyant: no net force at all, so it stays exactly at rest
  // (round-off of g - g only).
  for (int f = 0; f < 17; ++f) world->Step(still, kFrame);
  world->Pose(hf, &p);
  EXPECT_LT(p.velocity.norm(), 1e-9);
  EXPECT_LT(p.position.norm(), 1e-9);
  for (const ObjectHandle h : {hd, hp}) {
    world->Pose(h, &p);
    EXPECT_LT(p.velocity.norm(), 1e-9) << world->Spec(h)->object_id;
  }
}

// The velocity (m/s) a body of spec s has after one frame from rest in flow,
// without gravity, over a landing surface at deck_height (m), with or
// without the pressure-gradient force (the difference of two such runs is
// that force's work over the frame).
Eigen::Vector3d VelocityAfterOneFrame(const ObjectSpec& s, core::FlowField& flow,
                                      double deck_height, bool pressure_gradient) {
  WorldParams p;
  p.gravity_m_s2 = 0.0;
  p.ground.deck_height_m = deck_height;
  p.pressure_gradient_force = pressure_gradient;
  auto world = testing::MakeWorld(p);
  const ObjectHandle h = testing::AddOrFail(*world, s);
  EXPECT_TRUE(h.valid());
  world->Step(flow, kFrame);
  ObjectPose pose;
  world->Pose(h, &pose);
  return pose.velocity;
}

// A neutrally buoyant body (mass rho V) in air accelerating uniformly,
// u = a t x: the undisturbed pressure gradient -dp/dx = rho a pushes it as it
// pushes the air it displaces, so it accelerates with the air and the
// relative wind stays near zero (Maxey & Riley 1983: a neutrally buoyant
// particle follows the flow). Without that force only drag can accelerate
// it, which needs a relative wind w with q C_D A = rho V a.
TEST(AeroLoads, NeutrallyBuoyantBodyFollowsAcceleratingAir) {
  const double a = 20.0, edge = 0.5, volume = edge * edge * edge;
  auto lag_after = [&](bool pressure_gradient, double seconds) {
    WorldParams p;
    p.ground.deck_height_m = -1000.0;
    p.pressure_gradient_force = pressure_gradient;
    auto world = testing::MakeWorld(p);
    ObjectSpec s;
    s.object_id = "box";
    s.dimensions = {edge, edge, edge};
    s.mass_kg = kRho * volume;
    const ObjectHandle h = testing::AddOrFail(*world, s);
    EXPECT_TRUE(h.valid());
    core::UniformFlow air({0, 0, 0});
    while (world->time_s() + 0.5 * kFrame < seconds) {
      air.set_velocity({a * world->time_s(), 0, 0});
      world->Step(air, kFrame);
    }
    ObjectPose pose;
    world->Pose(h, &pose);
    return a * world->time_s() - pose.velocity.x();
  };
  // With the force: the flow is sampled once per frame and its rate of
  // change is a backward difference, so the body sees each frame's
  // acceleration one frame late and trails the air by at most one frame's
  // change, a dt = 1.16 m/s (drag on that lag only pulls it closer).
  const double with = lag_after(true, 1.0);
  EXPECT_LT(std::abs(with), 1.05 * a * kFrame);
  // Without it, drag alone must supply rho V a: q C_D A = rho V a gives
  // w = sqrt(2 V a / (C_D A)) >= 2.6 m/s for any face C_D <= 3 (Newtonian
  // front 2 plus base suction 0.6 and side friction): more than twice the lag above.
  const double without = lag_after(false, 1.0);
  EXPECT_GT(without, std::sqrt(2.0 * volume * a / (3.0 * edge * edge)));
}

// In a steady linear flow u = A x (a stagnation flow, A = diag(-k, 0, k)),
// the air at x accelerates at Du/Dt = A A x, so a body displacing V takes
// rho V A A x more than the drag of its relative wind. A heavy sphere barely
// moves in one frame, so the difference between worlds with and without the
// force is that force times the frame over the mass (the probes' central
// differences are exact in a linear flow).
TEST(AeroLoads, PressureGradientOfASteadyStagnationFlow) {
  class Stagnation final : public core::FlowField {
   public:
    void Velocity(const Eigen::Ref<const Eigen::Matrix3Xd>& x,
                  Eigen::Ref<Eigen::Matrix3Xd> u) override {
      for (Eigen::Index j = 0; j < x.cols(); ++j) u.col(j) = Eigen::Vector3d(-2.0 * x(0, j), 0, 2.0 * x(2, j));
    }
  };
  const double r = 0.5, m = 100.0, k = 2.0;
  const Eigen::Vector3d x0(3.0, 0.0, 2.0);
  ObjectSpec s;
  s.object_id = "ball";
  s.shape = ShapeKind::kSphere;
  s.dimensions = {r, 0, 0};
  s.mass_kg = m;
  s.initial_position = x0;
  Stagnation flow;
  auto velocity_after_frame = [&](bool pressure_gradient) {
    return VelocityAfterOneFrame(s, flow, -1000.0, pressure_gradient);
  };
  const double volume = 4.0 / 3.0 * kPi * r * r * r;
  // (1 + C_a) rho V A A x: the added mass's share of the air's acceleration
  // too, over the inertia m + C_a rho V.
  const Eigen::Vector3d expected =
      (1.0 + kCa) * kRho * volume * k * k * x0 * kFrame / (m + kCa * kRho * volume);
  const Eigen::Vector3d got = velocity_after_frame(true) - velocity_after_frame(false);
  // 1 %: the drag differs between the two runs only through the 5e-3 m/s
  // velocity difference against a 7.2 m/s relative wind (second order).
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(got[i], expected[i], 0.01 * expected.norm()) << "component " << i;
  }
}

// A body moving through a steady non-uniform flow: Du/Dt is the air's own
// acceleration, (u . grad) u = A A x in u = A x, whatever the body's
// velocity v. The force differences the air along the body's path, which
// gives du/dt|_path = A w (w the mean velocity since the last sample), and
// adds J (u - w): both w terms must cancel. A dense sphere falls through
// the stagnation flow for 10 frames (to 5.7 m/s, so A v reaches 11 m/s^2
// against |A A x| = 13 m/s^2; a sign or a missing velocity term would
// show, and so would the body's velocity at the sample in place of w,
// which differs from it by g dt / 2: k g dt / 2 = 0.57 m/s^2 per frame).
// The velocity the force adds is rho V / m times A A x integrated over the
// path: with the air sampled every sub-step, trapezoids over the frames'
// positions (the force is held over each sub-step from its start, v h / 2
// back along the path: 0.7 % in z, 0.4 % in all; the in-frame curvature of
// the path errs by g dt^2 / 12 of x, 0.2 % in z); sampled once per frame,
// held over the frame, at the frame's starting position (no quadrature
// error: measured 0.2 %).
TEST(AeroLoads, PressureGradientOnAMovingBodyIsTheAirsAcceleration) {
  constexpr double k = 2.0;
  class Stagnation final : public core::FlowField {
   public:
    void Velocity(const Eigen::Ref<const Eigen::Matrix3Xd>& x,
                  Eigen::Ref<Eigen::Matrix3Xd> u) override {
      for (Eigen::Index j = 0; j < x.cols(); ++j) u.col(j) = Eigen::Vector3d(-k * x(0, j), 0, k * x(2, j));
    }
  };
  const double r = 0.5, m = 1000.0;
  const int frames = 10;
  auto run = [&](bool pressure_gradient, bool every_substep, std::vector<Eigen::Vector3d>* path) {
    WorldParams p;
    p.ground.deck_height_m = -1000.0;
    p.flow_every_substep = every_substep;
    p.pressure_gradient_force = pressure_gradient;
    auto world = testing::MakeWorld(p);
    ObjectSpec s;
    s.object_id = "ball";
    s.shape = ShapeKind::kSphere;
    s.dimensions = {r, 0, 0};
    s.mass_kg = m;
    s.initial_position = {3.0, 0.0, 2.0};
    const ObjectHandle h = testing::AddOrFail(*world, s);
    EXPECT_TRUE(h.valid());
    Stagnation flow;
    ObjectPose pose;
    for (int f = 0; f < frames; ++f) {
      world->Pose(h, &pose);
      path->push_back(pose.position);
      world->Step(flow, kFrame);
    }
    world->Pose(h, &pose);
    path->push_back(pose.position);
    return pose.velocity;
  };
  const double volume = 4.0 / 3.0 * kPi * r * r * r;
  for (bool every_substep : {true, false}) {
    std::vector<Eigen::Vector3d> path, path_off;
    const Eigen::Vector3d got = run(true, every_substep, &path) - run(false, every_substep, &path_off);
    ASSERT_LT(path.back().z(), 0.5);  // It fell 1.5 m: v and A v are large.
    Eigen::Vector3d integral = Eigen::Vector3d::Zero();
    for (int f = 0; f < frames; ++f) {
      integral += (every_substep ? 0.5 * (path[f] + path[f + 1]) : path[f]) * kFrame;
    }
    const Eigen::Vector3d expected = (1.0 + kCa) * kRho * volume / (m + kCa * kRho * volume) * k *
                                     k * integral;  // A A = k^2 I here.
    // 1 % of the whole, above the quadrature errors above and the drag of
    // the 4e-3 m/s velocity difference (0.1 %); the body's velocity at the
    // sample in place of w errs 3.5 % in all once per frame (8 % in z).
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(got[i], expected[i], 0.01 * expected.norm())
          << "component " << i << (every_substep ? ", every sub-step" : ", once per frame");
    }
  }
}

// Near the landing surface the lower probe is under it, where a flow model
// owes no physical air (an image system, or nothing): the vertical
// derivative is then taken one-sided upward. A flow impinging on a deck at
// height zd, u = (k x, 0, -k (z - zd)) above it and zero below, accelerates
// the air at Du/Dt = k^2 (x, 0, z - zd); a flat heavy box hovering (no
// gravity) with its lower probe under the deck must take rho V Du/Dt, which
// the one-sided difference gives exactly in this linear flow (a central
// difference across the deck would take u = 0 there: 18 % short in z and
// -3.9 m/s^2 instead of 4 in x).
TEST(AeroLoads, PressureGradientNextToTheDeckIsDifferencedUpward) {
  constexpr double kDeck = 1.0, k = 2.0;
  class Impinging final : public core::FlowField {
   public:
    void Velocity(const Eigen::Ref<const Eigen::Matrix3Xd>& x,
                  Eigen::Ref<Eigen::Matrix3Xd> u) override {
      for (Eigen::Index j = 0; j < x.cols(); ++j) {
        const double z = x(2, j) - kDeck;
        u.col(j) = z >= 0.0 ? Eigen::Vector3d(k * x(0, j), 0, -k * z) : Eigen::Vector3d::Zero();
      }
    }
  };
  const Eigen::Vector3d d(2.0, 2.0, 0.2);
  const double m = 100.0, volume = d.prod();  // h = cbrt(0.8) / 2 = 0.46 m > 0.3 m.
  const Eigen::Vector3d x0(1.0, 0.0, kDeck + 0.3);   // Bottom face 0.2 m clear of the deck.
  ObjectSpec s;
  s.object_id = "plate";
  s.dimensions = d;
  s.mass_kg = m;
  s.initial_position = x0;
  Impinging flow;
  auto velocity_after_frame = [&](bool pressure_gradient) {
    return VelocityAfterOneFrame(s, flow, kDeck, pressure_gradient);
  };
  const Eigen::Vector3d rel(x0.x(), 0.0, x0.z() - kDeck);
  const Eigen::Vector3d expected =
      (1.0 + kCa) * kRho * volume * k * k * rel * kFrame / (m + kCa * kRho * volume);
  const Eigen::Vector3d got = velocity_after_frame(true) - velocity_after_frame(false);
  // 1 %, as for the stagnation flow: the drag of the two runs differs only
  // through their 2e-3 m/s velocity difference against a 2.1 m/s wind.
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(got[i], expected[i], 0.01 * expected.norm()) << "component " << i;
  }
}

TEST(AeroLoads, ShearFlowGivesTheAnalyticMoment) {
  auto world = MakeWorld(0.0);
  const double a = 0.5, z0 = 4.0, k = 3.0;  // Cube edge (m), centre height (m), shear (1/s).
  const double m = 1.0e4;  // Heavy, so one frame of motion leaves the relative wind unchanged.
  ObjectSpec s;
  s.object_id = "cube";
  s.shape = ShapeKind::kBox;
  s.dimensions = {a, a, a};
  s.mass_kg = m;
  s.initial_position = {0, 0, z0};
  ObjectHandle h = testing::AddOrFail(*world, s);
  ASSERT_TRUE(h.valid());
  testing::ShearFlow shear(k);
  world->Step(shear, kFrame);
  ObjectPose pose;
  ASSERT_TRUE(world->Pose(h, &pose));
  core::NewtonianBlendModel model;
  // Continuous-surface moment about the centre of u_x = k z on a cube of face
  // area A = a^2 (pressure q = 0.5 rho (k z)^2; zeta = z - z0):
  //   windward face  K2 0.5 rho k^2 int (z0 + zeta)^2 zeta dA = K2 rho k^2 z0 A a^2 / 12,
  //   two side faces (friction cd0)                          = cd0 rho k^2 z0 A a^2 / 6,
  //   top and bottom faces (friction at +-a/2)               = cd0 rho k^2 z0 A a^2 / 2.
  const double area = a * a;
  const double torque = kRho * k * k * z0 * area * a * a *
                        (model.k2 / 12.0 + model.cd0 / 6.0 + model.cd0 / 2.0);
  const double inertia = m * a * a / 6.0;
  const double expected_w = torque / inertia * kFrame;
  // 1 %: the 2 x 2 Gauss points integrate the cubic moment integrand exactly;
  // what is left is the change of the relative wind during the frame,
  // (F / m) dt / (k z0) ~ 1e-4.
  EXPECT_NEAR(pose.angular_velocity.y(), expected_w, 0.01 * expected_w);
  // Net force: windward K2 0.5 rho k^2 int (z0+zeta)^2 dA plus friction.
  const double i2 = area * (z0 * z0 + a * a / 12.0);  // int (z0 + zeta)^2 dA over a face.
  const double force = 0.5 * kRho * k * k *
                       (model.k2 * i2 + model.cd0 * 2.0 * i2 +
                        model.cd0 * area * (std::pow(z0 + a / 2, 2) + std::pow(z0 - a / 2, 2)));
  EXPECT_NEAR(pose.velocity.x(), force / m * kFrame, 0.01 * force / m * kFrame);
}

TEST(AeroLoads, ReferenceAreaScalesTheLoads) {
  // The same falling box with twice its geometric reference area falls at
  // 1/sqrt(2) of the terminal speed (drag ~ area x speed^2).
  double v[2];
  for (int i = 0; i < 2; ++i) {
    auto world = MakeWorld(9.80665);
    ObjectSpec s;
    s.object_id = "box";
    s.dimensions = {0.4, 0.4, 0.4};
    s.mass_kg = 5.0;
    s.aero.reference_area_m2 = i == 0 ? 0.0 : 2.0 * 0.16;
    ObjectHandle h = testing::AddOrFail(*world, s);
    ASSERT_TRUE(h.valid());
    core::UniformFlow still({0, 0, 0});
    for (int f = 0; f < 200; ++f) world->Step(still, kFrame);  // 11.6 s >> 5 Vt / g.
    ObjectPose pose;
    world->Pose(h, &pose);
    v[i] = -pose.velocity.z();
  }
  // Both are within 0.1 % of terminal after > 7 time constants (tanh(7)).
  EXPECT_NEAR(v[1] / v[0], 1.0 / std::sqrt(2.0), 2e-3);
}

TEST(AeroLoads, TabulatedCoefficients) {
  // A table with constant c_d = 1.5, c_l = 0.5, c_m = 0: a sphere of
  // reference area 0.2 m^2 held in a uniform wind along +x feels drag along
  // +x and lift along d x y_body = +z (header convention).
  auto table = std::make_shared<core::AeroTable>();
  table->alpha_rad = {-kPi, kPi};
  table->beta_rad = {0.0};
  table->cl = {0.5, 0.5};
  table->cd = {1.5, 1.5};
  table->cm = {0.0, 0.0};
  auto world = MakeWorld(0.0);
  ObjectSpec s;
  s.object_id = "tab";
  s.shape = ShapeKind::kSphere;
  s.dimensions = {0.3, 0, 0};
  s.mass_kg = 1.0e4;
  s.aero.table = table;
  s.aero.reference_area_m2 = 0.2;
  s.initial_position = {0, 0, 5};
  ObjectHandle h = testing::AddOrFail(*world, s);
  ASSERT_TRUE(h.valid());
  const double u = 20.0;
  core::UniformFlow wind({u, 0, 0});
  world->Step(wind, kFrame);
  ObjectPose pose;
  world->Pose(h, &pose);
  const double q = 0.5 * kRho * u * u;
  // 0.5 %: relative wind change in one frame, (F / m) dt / U ~ 1e-5.
  EXPECT_NEAR(pose.velocity.x() * s.mass_kg / kFrame, q * 0.2 * 1.5, 0.005 * q * 0.3);
  EXPECT_NEAR(pose.velocity.z() * s.mass_kg / kFrame, q * 0.2 * 0.5, 0.005 * q * 0.1);
  // Uniform flow, equal shares at symmetric points, c_m = 0: no moment.
  EXPECT_LT(pose.angular_velocity.norm(), 1e-9);
}

TEST(AeroLoads, OneFlowBatchPerFrameForAllControlPoints) {
  auto world = MakeWorld(0.0);
  for (int i = 0; i < 3; ++i) {
    ObjectSpec s;
    s.object_id = "box" + std::to_string(i);
    s.initial_position = {3.0 * i, 0, 5};
    ASSERT_TRUE(testing::AddOrFail(*world, s).valid());
  }
  ObjectSpec c;
  c.object_id = "cable";
  c.shape = ShapeKind::kCable;
  c.dimensions = {0.01, 0, 3.0};
  c.initial_position = {-5, 0, 10};
  ASSERT_TRUE(testing::AddOrFail(*world, c).valid());
  testing::CountingFlow flow({1, 0, 0});
  world->Step(flow, kFrame);
  EXPECT_EQ(flow.calls, 1);
  // 24 points per box (6 faces x 4) and 7 pressure-gradient probes, 2 per
  // cable link (no probes: a cable takes no pressure-gradient force).
  EXPECT_EQ(flow.last_points, 3 * (24 + 7) + 2 * 20);
  EXPECT_EQ(world->control_point_count(), flow.last_points);
}


TEST(AeroLoads, CylinderInCrossFlow) {
  // A heavy cylinder (axis y, so the wind along x is across it) held for one
  // frame: its drag is the face-coefficient integral around the
  // circumference (incidence pi/2 - theta at angle theta from the upstream
  // generator, element r dtheta l) plus skin friction cd0 on the two end caps
  // in grazing flow; lift cancels by symmetry.
  auto world = MakeWorld(0.0);
  const double r = 0.3, l = 1.2, m = 1.0e4, u = 15.0;
  ObjectSpec s;
  s.object_id = "drum";
  s.shape = ShapeKind::kCylinder;
  s.dimensions = {r, 0, l};
  s.mass_kg = m;
  s.initial_position = {0, 0, 5};
  s.initial_orientation = Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX()));
  ObjectHandle h = testing::AddOrFail(*world, s);
  ASSERT_TRUE(h.valid());
  core::UniformFlow wind({u, 0, 0});
  world->Step(wind, kFrame);
  ObjectPose pose;
  world->Pose(h, &pose);
  core::NewtonianBlendModel model;
  const int n = 100000;
  double cda = 0.0;
  for (int i = 0; i < n; ++i) {
    const double th = -kPi + (i + 0.5) * 2 * kPi / n;
    cda += core::FacePanelCoefficients(model, kPi / 2 - std::abs(th)).cd * r * l * (2 * kPi / n);
  }
  cda += 2.0 * model.cd0 * kPi * r * r;
  // Newtonian cross flow on diameter x length: about (2/3) K2 = 1.33 (the
  // small-angle blend adds a little near the shadow boundary).
  EXPECT_NEAR(cda / (2 * r * l), 2.0 / 3.0 * model.k2, 0.2);
  const double force = 0.5 * kRho * u * u * cda;
  // 2 %: 16 azimuthal strips integrate the smooth c_d(theta) to ~0.6 %
  // ((22.5 deg)^2 / 24); the relative wind barely changes in one frame of a
  // 10 t body (1e-5).
  EXPECT_NEAR(pose.velocity.x() * m / kFrame, force, 0.02 * force);
  EXPECT_LT(std::abs(pose.velocity.z()), 1e-9);
  EXPECT_LT(pose.angular_velocity.norm(), 1e-9);
}

TEST(AeroLoads, CapsuleFallsAndFlowCanBeSampledEverySubstep) {
  WorldParams p;
  p.flow_every_substep = true;
  p.ground.deck_height_m = -1000.0;
  auto world = testing::MakeWorld(p);
  ASSERT_NE(world, nullptr);
  ObjectSpec s;
  s.object_id = "pill";
  s.shape = ShapeKind::kCapsule;
  s.dimensions = {0.2, 0, 1.0};
  s.initial_position = {0, 0, 0};
  ASSERT_TRUE(testing::AddOrFail(*world, s).valid());
  testing::CountingFlow flow({0, 0, 0});
  world->Step(flow, kFrame);
  EXPECT_EQ(flow.calls, p.substeps_per_frame);
  // 32 side points + 2 x 64 hemisphere panels + 7 pressure-gradient probes.
  EXPECT_EQ(flow.last_points, 32 + 128 + 7);
  // Many frames of falling in still air stay finite and below free fall.
  for (int f = 0; f < 100; ++f) world->Step(flow, kFrame);
  ObjectPose pose;
  world->Pose(world->Find("pill"), &pose);
  EXPECT_TRUE(pose.position.allFinite());
  EXPECT_LT(-pose.velocity.z(), 9.80665 * world->time_s());
  EXPECT_GT(-pose.velocity.z(), 1.0);
}

}  // namespace
}  // namespace rw::physics
