// Sleeping on static ground (physics/src/sleep.cc,
// WorldParams::sleep_safety_factor): a box resting on the ground alone stays
// asleep while its load holds it in static equilibrium with the margin, and
// wakes (then moves as the awake model does) when it would not; a box that
// touches another keeps the load-change rule. The thresholds come from
// awake runs (sleeping off) of the same box in the same wind.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "rw/core/flow_field.h"
#include "rw/physics/world.h"
#include "test_world.h"

namespace rw::physics {
namespace {

using testing::kFrame;

WorldParams Params(bool sleeping) {
  WorldParams p;
  if (!sleeping) p.sleep_load_fraction = 0.0;
  return p;
}

ObjectSpec Block(const std::string& id, const Eigen::Vector3d& size, double mass, double friction) {
  ObjectSpec s;
  s.object_id = id;
  s.dimensions = size;
  s.mass_kg = mass;
  s.friction = friction;
  s.restitution = 0.0;
  s.initial_position = {0, 0, 0.5 * size.z()};
  return s;
}

// A 0.5 m cube of 10 kg with friction 0.5 (slides before it tips: its drag
// acts at about half its height, a quarter of its width's restoring arm).
ObjectSpec Cube() { return Block("cube", {0.5, 0.5, 0.5}, 10.0, 0.5); }
// A 0.3 x 0.3 x 1.2 m post of 20 kg with friction 1: it tips near a drag of
// a quarter of its weight, long before it could slide.
ObjectSpec Post() { return Block("post", {0.3, 0.3, 1.2}, 20.0, 1.0); }

double Tilt(const ObjectPose& p) {
  return std::acos(std::clamp((p.orientation * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0));
}

// Settles spec in still air (asleep if the world sleeps), then raises a wind
// along along (x by default) from u0 by rate (m/s per s) until the box has moved 1 cm or tilted
// 1 deg from where it settled; returns the wind then (m/s), and in *woke the
// wind at which it first woke (sleeping worlds; -1 if it never slept).
double Ramp(bool sleeping, const ObjectSpec& spec, double u0, double rate, double* woke = nullptr,
            const Eigen::Vector3d& along = Eigen::Vector3d::UnitX()) {
  auto world = testing::MakeWorld(Params(sleeping));
  const ObjectHandle h = testing::AddOrFail(*world, spec);
  core::UniformFlow wind({0, 0, 0});
  for (int i = 0; i < 30; ++i) world->Step(wind, kFrame);
  if (woke != nullptr) *woke = -1.0;
  if (sleeping) {
    EXPECT_EQ(world->asleep_count(), 1) << spec.object_id << " settled";
  }
  ObjectPose p0;
  world->Pose(h, &p0);
  bool was_asleep = world->asleep_count() == 1;
  for (double u = u0; u < 60.0; u += rate * kFrame) {
    wind.set_velocity(u * along);
    world->Step(wind, kFrame);
    if (was_asleep && world->asleep_count() == 0 && woke != nullptr && *woke < 0.0) *woke = u;
    was_asleep = was_asleep && world->asleep_count() == 1;
    ObjectPose p;
    world->Pose(h, &p);
    if ((p.position - p0.position).norm() > 0.002 || Tilt(p) > 0.2 * std::numbers::pi / 180.0) return u;
  }
  return -1.0;
}

// The same box in a sleeping world and in an awake one (sleeping off).
struct Pair {
  std::unique_ptr<World> sleeping, awake;
  ObjectHandle hs, ha;
};

// Returns the pair after seconds in wind.
Pair Settled(const ObjectSpec& spec, core::UniformFlow& wind, double seconds) {
  Pair p{testing::MakeWorld(Params(true)), testing::MakeWorld(Params(false)), {}, {}};
  p.hs = testing::AddOrFail(*p.sleeping, spec);
  p.ha = testing::AddOrFail(*p.awake, spec);
  for (double t = 0.0; t < seconds; t += kFrame) {
    p.sleeping->Step(wind, kFrame);
    p.awake->Step(wind, kFrame);
  }
  return p;
}

TEST(SleepGround, AFluctuatingWindBelowTheSlidingThresholdLeavesItAsleep) {
  // The awake cube starts to slide at u_slide; the load grows as u^2, so at
  // 0.8 u_slide +- 5 % (at most 0.71 of the sliding load, below s = 0.8) it
  // holds, and the sleeper stays asleep though its load changes by ~20 %
  // every half period (the load-change rule wakes it at 1 %).
  const double u_slide = Ramp(false, Cube(), 2.0, 0.5);
  ASSERT_GT(u_slide, 5.0);
  core::UniformFlow wind({0.8 * u_slide, 0, 0});
  Pair p = Settled(Cube(), wind, 1.5);
  ASSERT_EQ(p.sleeping->asleep_count(), 1);
  ObjectPose s0, a0, s1, a1;
  p.sleeping->Pose(p.hs, &s0);
  p.awake->Pose(p.ha, &a0);
  int asleep_frames = 0, frames = 0;
  for (double t = 0.0; t < 3.0; t += kFrame, ++frames) {
    wind.set_velocity({0.8 * u_slide * (1.0 + 0.05 * std::sin(2.0 * std::numbers::pi * t / 0.5)), 0, 0});
    p.sleeping->Step(wind, kFrame);
    p.awake->Step(wind, kFrame);
    asleep_frames += p.sleeping->asleep_count();
  }
  EXPECT_EQ(asleep_frames, frames);
  p.sleeping->Pose(p.hs, &s1);
  p.awake->Pose(p.ha, &a1);
  EXPECT_EQ(s1.position, s0.position);
  // The awake cube agrees it does not move: less than 1 mm in 3 s (the
  // contact's creep; a slide at this margin would go metres).
  EXPECT_LT((a1.position - a0.position).norm(), 1e-3);
}

TEST(SleepGround, AGustAboveTheSlidingThresholdWakesItAndItSlidesAsTheAwakeOne) {
  // Asleep at 0.7 u_slide; a gust to 1.2 u_slide for 0.5 s wakes it the
  // frame it starts, and it slides as far as the awake cube does (0.465 m;
  // their starts differ by the sleeper's frozen rest and the awake one's
  // sub-millimetre contact jitter: 2 mm allowed, they agree to 0.1 mm).
  const double u_slide = Ramp(false, Cube(), 2.0, 0.5);
  ASSERT_GT(u_slide, 5.0);
  core::UniformFlow wind({0.7 * u_slide, 0, 0});
  Pair p = Settled(Cube(), wind, 1.5);
  ASSERT_EQ(p.sleeping->asleep_count(), 1);
  ObjectPose s0, a0, s1, a1;
  p.sleeping->Pose(p.hs, &s0);
  p.awake->Pose(p.ha, &a0);
  wind.set_velocity({1.2 * u_slide, 0, 0});
  p.sleeping->Step(wind, kFrame);
  p.awake->Step(wind, kFrame);
  EXPECT_EQ(p.sleeping->asleep_count(), 0);
  for (double t = kFrame; t < 0.5; t += kFrame) {
    p.sleeping->Step(wind, kFrame);
    p.awake->Step(wind, kFrame);
  }
  wind.set_velocity({0.7 * u_slide, 0, 0});
  for (double t = 0.0; t < 1.0; t += kFrame) {
    p.sleeping->Step(wind, kFrame);
    p.awake->Step(wind, kFrame);
  }
  p.sleeping->Pose(p.hs, &s1);
  p.awake->Pose(p.ha, &a1);
  const double slid_awake = a1.position.x() - a0.position.x();
  EXPECT_GT(slid_awake, 0.2);
  EXPECT_NEAR(s1.position.x() - s0.position.x(), slid_awake, 0.002);
}

TEST(SleepGround, ATallBoxWakesAtTheMomentCriterionAndTipsAsTheAwakeOne) {
  // Raising the wind slowly (0.2 m/s per s, quasi-static): the awake post
  // tips at u_tip. Its overturning moment grows as u^2 against the
  // weight's W b / 2; the sleeper's check allows s times the weight's
  // moment about the support shrunk by the margin, W (b / 2 - margin), so
  // it wakes at u_tip sqrt(s (b / 2 - margin) / (b / 2)) (0.864 u_tip), and
  // then tips near the awake post's u_tip. Onsets are taken at 2 mm of
  // travel or 0.2 deg of tilt (the soft contact's lean before tipping: 0.05
  // deg). Tolerances: 1 % for the wake-up (the ramp's 0.012 m/s a frame and
  // the onset's detection; the roof's lift changes the ratio by < 0.5 %),
  // 2.5 % for the tip: the awake model's own tipping wind depends on its
  // loading history by that much (measured: 10.43 m/s awake from 5 m/s,
  // 10.62 m/s woken at 8.94 m/s; its lean differs by 0.03 deg).
  const WorldParams defaults;
  const double s = defaults.sleep_safety_factor, half = 0.15, margin = defaults.sleep_support_margin_m;
  const double u_tip = Ramp(false, Post(), 5.0, 0.2);
  ASSERT_GT(u_tip, 8.0);
  double woke = 0.0;
  const double u_tip_sleeping = Ramp(true, Post(), 5.0, 0.2, &woke);
  EXPECT_NEAR(woke / u_tip, std::sqrt(s * (half - margin) / half), 0.01);
  EXPECT_NEAR(u_tip_sleeping / u_tip, 1.0, 0.025);
}

TEST(SleepGround, AStackedBoxKeepsTheLoadChangeRule) {
  // A 3 % change of a 5 m/s wind changes the load by ~6 %, far from sliding:
  // a lone cube stays asleep; a cube on another (and the one under it, which
  // touches it) keeps the load-change rule and wakes.
  auto lone = testing::MakeWorld();
  auto stack = testing::MakeWorld();
  testing::AddOrFail(*lone, Cube());
  testing::AddOrFail(*stack, Cube());
  ObjectSpec top = Cube();
  top.object_id = "top";
  top.initial_position = {0, 0, 0.75};
  testing::AddOrFail(*stack, top);
  core::UniformFlow wind({5, 0, 0});
  for (int i = 0; i < 40; ++i) {
    lone->Step(wind, kFrame);
    stack->Step(wind, kFrame);
  }
  ASSERT_EQ(lone->asleep_count(), 1);
  ASSERT_EQ(stack->asleep_count(), 2);
  wind.set_velocity({5.15, 0, 0});
  lone->Step(wind, kFrame);
  stack->Step(wind, kFrame);
  EXPECT_EQ(lone->asleep_count(), 1);
  EXPECT_EQ(stack->asleep_count(), 0);
}

TEST(SleepGround, LiftAboveItsWeightWakesItAndItRisesAsTheAwakeOne) {
  // A 1 x 1 x 0.1 m slab of 2 kg with friction 1: its roof's separated
  // suction (Cp -0.6 on 1 m^2, bottom shielded) lifts it off above
  // sqrt(2 (m - rho V) g / (rho 0.6 A)) = 7.1 m/s (physics/README.md). A wind
  // stepped to 9 m/s (lift 1.6 W, N < 0) wakes the sleeper, asleep in still
  // air, the first frame, and it hops off the ground and is blown along
  // exactly as the awake slab (same pose to 1 mm: both start from rest).
  ObjectSpec slab = Block("slab", {1.0, 1.0, 0.1}, 2.0, 1.0);
  core::UniformFlow wind({0, 0, 0});
  Pair p = Settled(slab, wind, 1.5);
  ASSERT_EQ(p.sleeping->asleep_count(), 1);
  wind.set_velocity({9.0, 0, 0});
  p.sleeping->Step(wind, kFrame);
  p.awake->Step(wind, kFrame);
  EXPECT_EQ(p.sleeping->asleep_count(), 0);
  double top_s = 0.0, top_a = 0.0;
  ObjectPose ps, pa;
  for (double t = 0.0; t < 0.5; t += kFrame) {
    p.sleeping->Step(wind, kFrame);
    p.awake->Step(wind, kFrame);
    p.sleeping->Pose(p.hs, &ps);
    p.awake->Pose(p.ha, &pa);
    top_s = std::max(top_s, ps.position.z());
    top_a = std::max(top_a, pa.position.z());
  }
  EXPECT_GT(top_a, 0.06);  // 1 cm above its resting 0.05 m.
  EXPECT_NEAR(top_s, top_a, 1e-3);
  EXPECT_NEAR((ps.position - pa.position).norm(), 0.0, 1e-3);
  EXPECT_GT(pa.position.x(), 0.3);
}

}  // namespace
}  // namespace rw::physics
