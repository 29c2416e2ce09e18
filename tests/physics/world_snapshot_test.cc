// Snapshots (world_snapshot.cc): restore and replay, bit for bit, including
// the pressure-gradient force's air samples.
#include "rw/physics/world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "test_flows.h"
#include "test_world.h"

namespace rw::physics {
namespace {

using testing::Box;
using testing::kFrame;
using testing::MakeWorld;

TEST(WorldSnapshot, SnapshotRestoreReplaysBitIdentically) {
  auto world = MakeWorld();
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(testing::AddOrFail(*world, Box("box" + std::to_string(i), {0.1 * i, 0, 0.4 + 0.7 * i})).valid());
  }
  testing::ShearFlow flow(3.0);
  for (int f = 0; f < 10; ++f) world->Step(flow, kFrame);
  WorldSnapshot snap;
  world->SaveState(&snap);
  auto collect = [&]() {
    std::vector<double> v;
    std::vector<ObjectHandle> hs;
    world->Handles(&hs);
    for (ObjectHandle h : hs) {
      ObjectPose p;
      world->Pose(h, &p);
      v.insert(v.end(), {p.position.x(), p.position.y(), p.position.z(), p.velocity.x(),
                         p.angular_velocity.y()});
    }
    return v;
  };
  for (int f = 0; f < 30; ++f) world->Step(flow, kFrame);
  const std::vector<double> uninterrupted = collect();
  std::vector<double> replay[2];
  for (int r = 0; r < 2; ++r) {
    const core::Status restored = world->RestoreState(snap);
    ASSERT_TRUE(restored.ok()) << restored.message();
    EXPECT_EQ(world->frames(), 10);
    for (int f = 0; f < 30; ++f) world->Step(flow, kFrame);
    replay[r] = collect();
  }
  // Every replay from the snapshot is bit-identical.
  ASSERT_EQ(replay[0].size(), replay[1].size());
  EXPECT_EQ(std::memcmp(replay[0].data(), replay[1].data(), replay[0].size() * sizeof(double)), 0);
  // ODE renormalizes a quaternion that is set, which may change its last
  // bit, so a replay agrees with the uninterrupted run to round-off grown
  // over 30 frames of contacts (1e-9 m or m/s is far below any physical scale).
  ASSERT_EQ(replay[0].size(), uninterrupted.size());
  for (size_t i = 0; i < uninterrupted.size(); ++i) {
    EXPECT_NEAR(replay[0][i], uninterrupted[i], 1e-9) << i;
  }
  // A snapshot of another object set is refused.
  ASSERT_TRUE(testing::AddOrFail(*world, Box("extra", {5, 5, 1})).valid());
  const core::Status refused = world->RestoreState(snap);
  EXPECT_FALSE(refused.ok());
  EXPECT_NE(refused.message().find("different object set"), std::string::npos);
}

// The pressure-gradient force differences the air at each body's centre
// between frames, so the last sample and its time are state: a snapshot
// must carry them. In a gusting wind (Du/Dt up to 4 m/s x 2 pi / 0.5 s =
// 50 m/s^2 on 0.2 kg of displaced air: 10 N on a 1 kg box) a replay from a
// snapshot restored into a fresh world with the same objects (which never
// sampled the air) must give the bits of a replay in the world that saved
// it, and both must match the uninterrupted run.
TEST(WorldSnapshot, SnapshotCarriesThePressureGradientState) {
  testing::GustFlow flow(4.0, 0.5, 1.0);
  auto make = [](bool pressure_gradient) {
    WorldParams p;
    p.pressure_gradient_force = pressure_gradient;
    auto w = MakeWorld(p);
    for (int i = 0; i < 3; ++i) {
      ObjectSpec s = Box("box" + std::to_string(i), {1.5 * i, 0, 0.5 + 0.8 * i});
      s.dimensions = {0.3, 0.6, 0.9};  // 0.16 m^3: 0.2 kg of air.
      s.mass_kg = 1.0;
      EXPECT_TRUE(testing::AddOrFail(*w, s).valid());
    }
    return w;
  };
  auto run = [&](World& w, int frames) {
    for (int f = 0; f < frames; ++f) {
      flow.t = w.time_s();
      w.Step(flow, kFrame);
    }
  };
  auto collect = [](const World& w) {
    std::vector<double> v;
    std::vector<ObjectHandle> hs;
    w.Handles(&hs);
    for (ObjectHandle h : hs) {
      ObjectPose p;
      w.Pose(h, &p);
      v.insert(v.end(), {p.position.x(), p.position.y(), p.position.z(), p.orientation.w(),
                         p.orientation.x(), p.orientation.y(), p.orientation.z(), p.velocity.x(),
                         p.velocity.y(), p.velocity.z(), p.angular_velocity.x(),
                         p.angular_velocity.y(), p.angular_velocity.z()});
    }
    return v;
  };
  auto world = make(true);
  run(*world, 10);
  WorldSnapshot snap;
  world->SaveState(&snap);
  run(*world, 20);
  const std::vector<double> uninterrupted = collect(*world);
  core::Status restored = world->RestoreState(snap);
  ASSERT_TRUE(restored.ok()) << restored.message();
  run(*world, 20);
  const std::vector<double> replay = collect(*world);
  auto fresh = make(true);
  restored = fresh->RestoreState(snap);
  ASSERT_TRUE(restored.ok()) << restored.message();
  EXPECT_EQ(fresh->time_s(), snap.time_s);
  run(*fresh, 20);
  const std::vector<double> fresh_replay = collect(*fresh);
  ASSERT_EQ(replay.size(), fresh_replay.size());
  EXPECT_EQ(std::memcmp(replay.data(), fresh_replay.data(), replay.size() * sizeof(double)), 0);
  // Round-off only, as in SnapshotRestoreReplaysBitIdentically (ODE
  // renormalizes the restored quaternions); a lost air sample would miss a
  // frame's Du/Dt, 10 N x 0.058 s = 0.58 m/s on a 1 kg box.
  ASSERT_EQ(replay.size(), uninterrupted.size());
  for (size_t i = 0; i < uninterrupted.size(); ++i) {
    EXPECT_NEAR(replay[i], uninterrupted[i], 1e-9) << i;
  }
  // The force is exercised: without it the same 30 frames end elsewhere by
  // far more than round-off (a frame's Du/Dt impulse alone is 0.58 m/s).
  auto off = make(false);
  run(*off, 30);
  const std::vector<double> without = collect(*off);
  ASSERT_EQ(without.size(), uninterrupted.size());
  double largest = 0.0;
  for (size_t i = 0; i < without.size(); ++i) {
    largest = std::max(largest, std::abs(without[i] - uninterrupted[i]));
  }
  EXPECT_GT(largest, 0.05);
}

}  // namespace
}  // namespace rw::physics
