// Objects on the ground in a wind: the sliding, tipping and lift-off
// thresholds (both sides of each; lift-off from the roof suction of the
// separated-flow face model with the underside shielded by the ground), rest
// detection and waking, the finite deck's edges.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <memory>
#include <string>

#include "rw/core/aero_coefficients.h"
#include "rw/core/flow_field.h"
#include "rw/physics/world.h"
#include "test_world.h"

namespace rw::physics {
namespace {

constexpr double kFrame = 1.0 / 17.19;  // UH-60A blade passage (s).
constexpr double kRho = 1.225;
constexpr double kG = 9.80665;

std::unique_ptr<World> MakeWorld(const GroundParams& ground = {}, bool pressure_gradient = true) {
  WorldParams p;
  p.ground = ground;
  p.pressure_gradient_force = pressure_gradient;
  return testing::MakeWorld(p);
}

void RunFor(World* world, core::FlowField& flow, double seconds) {
  const double end = world->time_s() + seconds;
  while (world->time_s() + 0.5 * kFrame < end) world->Step(flow, kFrame);
}

// Tilt of a body's z axis from the vertical (rad).
double Tilt(const ObjectPose& p) {
  return std::acos(std::clamp((p.orientation * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0));
}

// A cube on the ground in a wind along its x axis. Drag (face coefficients):
// windward face K2 A, the top and two side faces in grazing flow cd0 A each,
// the bottom face shielded by the ground, leeward none: D = q (K2 + 3 cd0) A.
// The top face is at separated-flow suction: lift L = -cp_separated q A (the
// side faces' suction cancels). It slides when D > mu (W - L), i.e. at
// q = mu W / (A (K2 + 3 cd0 - mu cp_separated)), W = (m - rho V) g its
// weight less its buoyancy (1.5 % here) (mu < w / h = 1, so it slides before
// it tips, and sliding does not tip it).
struct SlideResult {
  double displacement;
  double tilt;
  double wind;     // Wind speed (m/s).
  double seconds;  // Time the wind blew (s).
};

// The contacts' compliance: a contact of the default CFM (1e-7) and ERP
// (0.2) at the default 4.8 ms sub-step is a spring of ERP / (h CFM) = 4e8
// N/m, so the weights here (<= 600 N, over several contact points) press
// it in by ~1 um: 10 um bounds it.
constexpr double kCompliance = 1e-5;

// The box in SlideAt sliding from speed v0 (m/s) on friction mu in a steady
// wind u (m/s) along x, by the same loads as the threshold: drag
// q (K2 + 3 cd0) a^2 and roof lift -cp_separated q a^2 at the relative wind
// q = rho (u - v)^2 / 2, friction mu (W - L), inertia m + C_a rho a^3 (the
// added mass). Returns the distance (m) and speed (m/s) after `seconds`
// (fine explicit steps of 10 us: converged to 1e-4).
struct SlideModel {
  double distance;
  double speed;
};
SlideModel SlidingCube(double a, double m, double mu, double u, double v0, double seconds) {
  const core::NewtonianBlendModel model;
  const double weight = (m - kRho * a * a * a) * kG;
  const double inertia = m + WorldParams{}.added_mass_coefficient * kRho * a * a * a;
  double v = v0, x = 0.0;
  const double dt = 1e-5;
  for (double t = 0.0; t < seconds; t += dt) {
    const double q = 0.5 * kRho * (u - v) * (u - v);
    const double force = q * (model.k2 + 3.0 * model.cd0) * a * a -
                         mu * (weight + model.cp_separated * q * a * a);
    v += std::max(force, 0.0) / inertia * dt;
    x += v * dt;
  }
  return {x, v};
}

SlideResult SlideAt(double wind_factor) {
  // The wind is switched on in one frame: the pressure gradient of air
  // accelerating by U in dt kicks the box by rho V U / m = 0.18 m/s (a real
  // gust's impulse, tested in aero_loads_test), which slides it 2 cm below
  // the steady threshold. The thresholds here are for a steady wind, so
  // that force is off.
  auto world = MakeWorld({}, false);
  const double a = 0.5, m = 10.0, mu = 0.5;
  ObjectSpec s;
  s.object_id = "cube";
  s.dimensions = {a, a, a};
  s.mass_kg = m;
  s.friction = mu;
  s.restitution = 0.0;
  s.initial_position = {0, 0, a / 2};
  ObjectHandle h = testing::AddOrFail(*world, s);
  EXPECT_TRUE(h.valid());
  core::NewtonianBlendModel model;
  const double weight = (m - kRho * a * a * a) * kG;
  const double u_slide = std::sqrt(
      2.0 * mu * weight /
      (kRho * (model.k2 + 3.0 * model.cd0 - mu * model.cp_separated) * a * a));
  core::UniformFlow wind({0, 0, 0});
  RunFor(world.get(), wind, 0.5);  // Settle on the contacts.
  ObjectPose p0, p1;
  world->Pose(h, &p0);
  wind.set_velocity({wind_factor * u_slide, 0, 0});
  const double t0 = world->time_s();
  RunFor(world.get(), wind, 2.0);
  world->Pose(h, &p1);
  return {p1.position.x() - p0.position.x(), Tilt(p1), wind_factor * u_slide,
          world->time_s() - t0};
}

TEST(Contact, BoxSlidesOnlyWhenDragExceedsFriction) {
  // 5 % below the analytic threshold: static friction holds; only the
  // contacts' compliance and settling move it (measured 2 um).
  const SlideResult below = SlideAt(0.95);
  RecordProperty("creep_below_m", std::to_string(below.displacement));
  EXPECT_LT(std::abs(below.displacement), 10.0 * kCompliance);
  // 5 % above: the net force is (1.05^2 - 1) mu m g = 0.1025 mu m g, a =
  // 0.5 m/s^2 at first, less as the box picks up speed and the relative
  // wind drops: the sliding model gives 0.588 m in the 1.98 s (measured
  // 0.590 m). The net force is a tenth of the drag, so 5 % of the distance
  // is the drag (or the friction) to 0.5 %.
  const SlideResult above = SlideAt(1.05);
  const SlideModel expected = SlidingCube(0.5, 10.0, 0.5, above.wind, 0.0, above.seconds);
  RecordProperty("slide_above_m", std::to_string(above.displacement) + " model " +
                                      std::to_string(expected.distance));
  EXPECT_NEAR(above.displacement, expected.distance, 0.05 * expected.distance);
  // Slides, does not tip (mu = 0.5 < w / h = 1): it leans only by the
  // contacts' compliance (measured 8e-6 rad); 1e-3 rad is a hundred times
  // that and 1/800 of the 45 deg at which a cube tips over.
  EXPECT_LT(above.tilt, 1e-3);
}

// A tall box (w x d x h = 0.3 x 0.3 x 1.2, wind along x) with high friction
// tips about its leeward bottom edge when the aerodynamic moment about that
// edge exceeds the restoring moment (W - L) w / 2, W = (m - rho V) g (the
// buoyancy is 0.7 % of the weight here), L = -cp_separated q w d
// the top face's suction lift (at the face centre, arm w / 2). Moment per
// unit q (uniform pressure acts at each face's centre): windward face K2 d h
// at h/2; two side faces cd0 w h at h/2; top face cd0 w d at h; the bottom
// face is shielded by the ground; the side faces' suction cancels.
double TipAt(double wind_factor, double seconds) {
  // A steady-wind threshold: the one-frame wind step's pressure-gradient
  // impulse (1 + C_a) rho V U, which alone rocks the box over from 0.95 of
  // the threshold, is off as in SlideAt.
  auto world = MakeWorld({}, false);
  const double w = 0.3, d = 0.3, h = 1.2, m = 20.0;
  ObjectSpec s;
  s.object_id = "tall";
  s.dimensions = {w, d, h};
  s.mass_kg = m;
  s.friction = 1.0;  // Slide needs D > m g; tipping needs only D ~ m g w / h.
  s.restitution = 0.0;
  s.initial_position = {0, 0, h / 2};
  ObjectHandle handle = testing::AddOrFail(*world, s);
  EXPECT_TRUE(handle.valid());
  core::NewtonianBlendModel model;
  const double moment_per_q = model.k2 * d * h * h / 2 + 2 * model.cd0 * w * h * h / 2 +
                              model.cd0 * w * d * h;
  const double weight = (m - kRho * w * d * h) * kG;
  const double q_tip = weight * w / 2 / (moment_per_q - model.cp_separated * w * d * w / 2);
  const double u_tip = std::sqrt(2.0 * q_tip / kRho);
  core::UniformFlow wind({0, 0, 0});
  RunFor(world.get(), wind, 0.5);
  wind.set_velocity({wind_factor * u_tip, 0, 0});
  double max_tilt = 0.0;
  const double end = world->time_s() + seconds;
  ObjectPose p;
  while (world->time_s() + 0.5 * kFrame < end) {
    world->Step(wind, kFrame);
    world->Pose(handle, &p);
    max_tilt = std::max(max_tilt, Tilt(p));
  }
  return max_tilt;
}

TEST(Contact, TallBoxTipsOnlyWhenAeroMomentExceedsRestoringMoment) {
  // 5 % below (in wind speed, 10 % in moment): stays upright; the compliant
  // contacts let it lean (measured 1.2e-4 rad): 2e-3 rad (0.11 deg) is 17
  // times that and 1/120 of the atan(w / h) = 14 deg past which gravity
  // tips it on.
  EXPECT_LT(TipAt(0.95, 4.0), 2e-3);
  // 5 % above: a net moment of 0.1 m g w / 2 = 2.9 N m on an inertia about
  // the edge of m (w^2 + h^2) / 3 = 10.2 kg m^2 starts it; past atan(w / h)
  // = 14 deg gravity helps, so within 6 s it is down (> 60 deg).
  EXPECT_GT(TipAt(1.05, 6.0), 60.0 * std::numbers::pi / 180.0);
}

// A flat box (a x b x h = 1 x 1 x 0.1 m) resting on the ground in a uniform
// horizontal wind U along x: its top face is in grazing flow and at the
// separated-flow suction cp_separated, its bottom face is shielded by the
// ground, so the wind lifts it with L = -cp_separated q a b (the side faces'
// suction cancels; the windward face's pressure is horizontal).
constexpr double kFlatA = 1.0, kFlatB = 1.0, kFlatH = 0.1;

TEST(Contact, RoofSuctionLiftOfAFlatBoxOnTheGround) {
  // Without gravity, the box starts from rest on the ground: after one frame
  // its momentum is the aerodynamic impulse. A heavy box (1000 kg) is
  // barely moved by it: its bottom face, placed 0.5 mm up (1 % of the 5 cm
  // shielding gap), is 1 % exposed at the start of the frame and 1.5 % at
  // its end (the lift raises it by a t^2 / 2 = 0.25 mm), and that share of
  // its own suction cancels the roof's: the lift is 1-1.5 % below the
  // shielded value (measured 1.25 %). The box's speed (3 mm/s) changes the
  // relative wind's q by < 0.03 %: 0.1 % more either side.
  WorldParams params;
  params.gravity_m_s2 = 0.0;
  auto world = testing::MakeWorld(params);
  ASSERT_NE(world, nullptr);
  const double m = 1000.0, u = 20.0, q = 0.5 * kRho * u * u;
  ObjectSpec s;
  s.object_id = "flat";
  s.dimensions = {kFlatA, kFlatB, kFlatH};
  s.mass_kg = m;
  s.friction = 0.0;
  s.restitution = 0.0;
  s.initial_position = {0, 0, kFlatH / 2 + 0.0005};
  ObjectHandle h = testing::AddOrFail(*world, s);
  ASSERT_TRUE(h.valid());
  core::UniformFlow wind({u, 0, 0});
  world->Step(wind, kFrame);
  ObjectPose p;
  world->Pose(h, &p);
  const core::NewtonianBlendModel model;
  const double lift = -model.cp_separated * q * kFlatA * kFlatB;
  RecordProperty("lift_n", std::to_string(p.velocity.z() * m / kFrame) + " shielded " +
                              std::to_string(lift));
  EXPECT_GE(p.velocity.z() * m / kFrame, (1.0 - 0.015 - 0.001) * lift);
  EXPECT_LE(p.velocity.z() * m / kFrame, (1.0 - 0.01 + 0.001) * lift);
  // Drag: windward face K2 b h, top and side faces cd0 (skin friction);
  // the bottom face's 1-1.5 % exposure adds that share of its skin friction
  // (+0.06 %) and the relative wind falls by < 0.03 %: measured +0.03 %,
  // asserted within 0.2 %.
  const double drag = q * (model.k2 * kFlatB * kFlatH +
                           model.cd0 * (kFlatA * kFlatB + 2 * kFlatA * kFlatH));
  RecordProperty("drag_n", std::to_string(p.velocity.x() * m / kFrame) + " analytic " +
                               std::to_string(drag));
  EXPECT_NEAR(p.velocity.x() * m / kFrame, drag, 0.002 * drag);
  // The same box in free air (well above the ground): top and bottom suction
  // cancel, no lift (round-off of the symmetric panel sum only).
  ObjectSpec s2 = s;
  s2.object_id = "aloft";
  s2.initial_position = {0, 10, 5};
  ObjectHandle h2 = testing::AddOrFail(*world, s2);
  ASSERT_TRUE(h2.valid());
  world->Step(wind, kFrame);
  world->Pose(h2, &p);
  EXPECT_LT(std::abs(p.velocity.z() * m / kFrame), 1e-9 * lift);
}

// The flat box of mass m in a wind of wind_factor times the analytic
// lift-off speed; returns the highest rise of its centre (m) in 2 s.
// Analytic lift-off: the box leaves the ground when the suction lift
// overcomes the weight less the buoyancy, W = (m - rho a b h) g (1.2 % less
// than m g here), q_lift = W / (-cp a b), or, slightly earlier, when the
// windward face's drag moment about the leeward bottom edge overcomes what
// is left of the restoring moment: q (K2 b h^2/2 + skin-friction terms)
// > (W - L) a / 2, i.e. q_tip = (W a / 2) / (M' + (-cp) a^2 b / 2). The
// lift-off speed is the lower of the two, U = sqrt(2 min(q_lift, q_tip) / rho)
// (here q_tip = 0.96 q_lift: it lifts its windward edge first).
double FlatBoxRiseAt(double wind_factor, double* u_off) {
  auto world = MakeWorld();
  const double m = 10.0;
  ObjectSpec s;
  s.object_id = "flat";
  s.dimensions = {kFlatA, kFlatB, kFlatH};
  s.mass_kg = m;
  s.friction = 3.0;  // Keeps it from sliding below lift-off (drag 0.21 q vs mu (m g - L)).
  s.restitution = 0.0;
  s.initial_position = {0, 0, kFlatH / 2};
  ObjectHandle h = testing::AddOrFail(*world, s);
  EXPECT_TRUE(h.valid());
  const core::NewtonianBlendModel model;
  const double cp = model.cp_separated;
  const double weight = (m - kRho * kFlatA * kFlatB * kFlatH) * kG;
  const double q_lift = weight / (-cp * kFlatA * kFlatB);
  const double moment_per_q = model.k2 * kFlatB * kFlatH * kFlatH / 2 +
                              2 * model.cd0 * kFlatA * kFlatH * kFlatH / 2 +
                              model.cd0 * kFlatA * kFlatB * kFlatH;
  const double q_tip = weight * kFlatA / 2 / (moment_per_q - cp * kFlatA * kFlatA * kFlatB / 2);
  *u_off = std::sqrt(2.0 * std::min(q_lift, q_tip) / kRho);
  core::UniformFlow wind({0, 0, 0});
  RunFor(world.get(), wind, 0.5);  // Settle on the contacts.
  ObjectPose p;
  world->Pose(h, &p);
  const double z0 = p.position.z();
  wind.set_velocity({wind_factor * *u_off, 0, 0});
  double rise = 0.0;
  const double end = world->time_s() + 2.0;
  while (world->time_s() + 0.5 * kFrame < end) {
    world->Step(wind, kFrame);
    world->Pose(h, &p);
    rise = std::max(rise, p.position.z() - z0);
  }
  return rise;
}

TEST(Contact, FlatBoxLiftsOffOnlyAboveTheAnalyticSpeed) {
  double u_off = 0.0;
  // 5 % below (10 % in q): it stays on the ground; the compliant contacts
  // could let its centre move by ~1 um (measured: it never rises).
  EXPECT_LT(FlatBoxRiseAt(0.95, &u_off), kCompliance);
  RecordProperty("lift_off_speed_m_s", std::to_string(u_off));
  // 5 % above: the net upward force at the start is (1.05^2 - 1) m g ~ 0.1 m g
  // and the box lifts its windward edge. The rise is self-limiting in this
  // model: as the gap opens, the bottom face loses its ground shielding
  // (linearly over 5 cm) and its own suction cancels the roof's, so the
  // 10 % excess is used up by a mean gap of at most 10 % of 5 cm, 5 mm,
  // which bounds the centre's rise. Measured 1.07 mm (below that estimate,
  // which leaves out that the box tips about its leeward edge rather than
  // heaving): assert 0.5-5 mm, i.e. off the ground by 50 times the bound
  // of the case below, and self-limited.
  const double rise = FlatBoxRiseAt(1.05, &u_off);
  RecordProperty("rise_above_m", std::to_string(rise));
  EXPECT_GT(rise, 50.0 * kCompliance);
  EXPECT_LT(rise, 0.1 * WorldParams{}.ground_shield_gap_m);
  // 50 % above (q 2.25 times): the net lift 1.25 m g needs most of the
  // shielding gone: the centre rises by more than 2 cm (half the 5 cm gap
  // less the tilt geometry).
  EXPECT_GT(FlatBoxRiseAt(1.5, &u_off), 0.02);
}

TEST(Contact, RestIsReportedAndABodyWakesWhenTheFlowChanges) {
  auto world = MakeWorld();
  ObjectSpec s;
  s.object_id = "box";
  s.dimensions = {0.5, 0.5, 0.5};
  s.mass_kg = 10.0;
  s.friction = 0.5;
  s.initial_position = {0, 0, 0.35};  // Dropped from 0.1 m.
  ObjectHandle h = testing::AddOrFail(*world, s);
  ASSERT_TRUE(h.valid());
  core::UniformFlow wind({0, 0, 0});
  ObjectPose p;
  world->Step(wind, kFrame);
  world->Pose(h, &p);
  EXPECT_FALSE(p.at_rest);
  RunFor(world.get(), wind, 2.0);
  world->Pose(h, &p);
  EXPECT_TRUE(p.at_rest);
  // Resting on its face: centre at half the edge above the ground, sunk by
  // no more than the contact surface layer (ODE corrects only the depth
  // beyond it) plus the compliance (measured 0.15 mm).
  const double layer = WorldParams{}.contact_surface_layer_m;
  EXPECT_LE(p.position.z(), 0.25 + kCompliance);
  EXPECT_GE(p.position.z(), 0.25 - layer - kCompliance);
  // Twice the sliding threshold of SlideAt (11.7 m/s): it moves and is no
  // longer at rest within a few frames, at the speed of the sliding model
  // plus the kick of the air accelerating from 0 to U in one frame
  // ((1 + C_a) rho V U / (m + C_a rho V) = 0.57 m/s, pressure-gradient force
  // and added mass): 4.35 m/s after the 5 frames (4.00 without the kick;
  // measured 4.38). 3 %: the ODE sub-steps' first-order integration of a
  // drag that falls by ~1 % per sub-step, and the kick spread over the
  // first frame; less than the kick's 8 %.
  const double u = 25.0;
  wind.set_velocity({u, 0, 0});
  const double t0 = world->time_s();
  RunFor(world.get(), wind, 0.3);
  world->Pose(h, &p);
  EXPECT_FALSE(p.at_rest);
  const double v_rho = kRho * 0.125, c_a = WorldParams{}.added_mass_coefficient;
  const double kick = (1.0 + c_a) * v_rho * u / (10.0 + c_a * v_rho);
  const double expected = SlidingCube(0.5, 10.0, 0.5, u, kick, world->time_s() - t0).speed;
  RecordProperty("woken_speed_m_s", std::to_string(p.velocity.x()) + " model " +
                                        std::to_string(expected));
  EXPECT_NEAR(p.velocity.x(), expected, 0.03 * expected);
}

TEST(Contact, ObjectsFallOffTheEdgeOfAFiniteDeck) {
  GroundParams g;
  g.finite_deck = true;
  g.deck_height_m = 5.0;
  g.deck_size_m = {10.0, 10.0};
  g.deck_thickness_m = 1.0;
  g.lower_ground_height_m = 0.0;
  auto world = MakeWorld(g);
  ObjectSpec on;
  on.object_id = "on_deck";
  on.shape = ShapeKind::kSphere;
  on.dimensions = {0.2, 0, 0};
  on.restitution = 0.0;
  on.initial_position = {0, 0, 5.5};
  ObjectSpec off = on;
  off.object_id = "off_deck";
  off.initial_position = {7.0, 0, 5.5};  // Beyond the 5 m half-width.
  ObjectHandle h_on = testing::AddOrFail(*world, on);
  ObjectHandle h_off = testing::AddOrFail(*world, off);
  ASSERT_TRUE(h_on.valid() && h_off.valid());
  core::UniformFlow still({0, 0, 0});
  RunFor(world.get(), still, 3.0);
  ObjectPose p_on, p_off;
  world->Pose(h_on, &p_on);
  world->Pose(h_off, &p_off);
  // Resting spheres: centre one radius above their surface, sunk by no more
  // than the contact surface layer plus the compliance (measured 1.0 mm
  // both).
  const double layer = WorldParams{}.contact_surface_layer_m;
  for (const double z : {p_on.position.z() - 5.0, p_off.position.z()}) {
    EXPECT_LE(z, 0.2 + kCompliance);
    EXPECT_GE(z, 0.2 - layer - kCompliance);
  }
}

TEST(Contact, BoxesStackAndCollide) {
  auto world = MakeWorld();
  ObjectSpec low;
  low.object_id = "low";
  low.dimensions = {1, 1, 0.5};
  low.mass_kg = 50;
  low.restitution = 0.0;
  low.initial_position = {0, 0, 0.25};
  ObjectSpec high = low;
  high.object_id = "high";
  high.mass_kg = 10;
  high.initial_position = {0, 0, 1.0};
  ObjectHandle hl = testing::AddOrFail(*world, low);
  ObjectHandle hh = testing::AddOrFail(*world, high);
  ASSERT_TRUE(hl.valid() && hh.valid());
  core::UniformFlow still({0, 0, 0});
  RunFor(world.get(), still, 3.0);
  ObjectPose p;
  world->Pose(hh, &p);
  // The upper box rests on the lower one: centre at 0.5 + 0.25, sunk by no
  // more than two contact surface layers (box on ground, box on box) plus
  // their compliances (measured 1.04 mm).
  const double layer = WorldParams{}.contact_surface_layer_m;
  EXPECT_LE(p.position.z(), 0.75 + 2.0 * kCompliance);
  EXPECT_GE(p.position.z(), 0.75 - 2.0 * layer - 2.0 * kCompliance);
  EXPECT_TRUE(p.at_rest);
}

TEST(Contact, RestitutionSetsTheReboundHeight) {
  // A sphere dropped from rest hits the ground at sqrt(2 g h) and leaves at
  // e times that (ODE's bounce acts on the normal contact velocity), so it
  // rises to e^2 h. Aerodynamics off (k1 = k2 = cd0 = 0) to isolate
  // contact; the added mass (0.26 % of the ball's) delays the impact by 0.6
  // ms. Contacts are found at sub-step starts, so the ball sinks into the
  // ground by up to one sub-step's travel, sqrt(2 g h) h_sub = 2.1 cm,
  // before it rebounds from there: the apex is low by up to that depth,
  // whatever e is (drop heights 1.000-1.014 m in 2 mm steps gave 0.81-1.01
  // e^2 h at e = 0.3, 0.97-0.99 at e = 0.7, with or without the added mass).
  const double h_sub = kFrame / WorldParams{}.substeps_per_frame;
  for (double e : {0.3, 0.7}) {
    auto world = MakeWorld();
    ObjectSpec s;
    s.object_id = "ball";
    s.shape = ShapeKind::kSphere;
    s.dimensions = {0.1, 0, 0};
    s.mass_kg = 1.0;
    s.restitution = e;
    s.aero.k1 = s.aero.k2 = s.aero.cd0 = 0.0;
    const double h = 1.0;
    s.initial_position = {0, 0, 0.1 + h};
    ObjectHandle handle = testing::AddOrFail(*world, s);
    ASSERT_TRUE(handle.valid());
    core::UniformFlow still({0, 0, 0});
    ObjectPose p;
    bool bounced = false;
    double apex = 0.0;
    for (int f = 0; f < static_cast<int>(1.5 / kFrame); ++f) {
      world->Step(still, kFrame);
      world->Pose(handle, &p);
      if (p.velocity.z() > 0.0) bounced = true;
      if (bounced) apex = std::max(apex, p.position.z() - 0.1);
    }
    ASSERT_TRUE(bounced);
    // Above: 5 % of e^2 h, for the impact speed's error within a sub-step
    // (g h_sub / v_impact ~ 1 %, 2 % in height) and the 1 mm contact layer.
    // Below: that, the sinking depth, and the once-per-frame sampling of
    // the apex (at most g dt^2 / 8 = 4 mm low). A rebound at e instead of
    // e^2 (0.3 h) or none fails either bound at both e.
    const double sink = std::sqrt(2.0 * kG * h) * h_sub;
    EXPECT_LT(apex, 1.05 * e * e * h) << "e = " << e;
    EXPECT_GT(apex, 0.95 * e * e * h - sink - kG * kFrame * kFrame / 8.0) << "e = " << e;
  }
}

}  // namespace
}  // namespace rw::physics
