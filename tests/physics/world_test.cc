// The world's bookkeeping: validation, handles, guards and events,
// snapshots, and determinism (same inputs, same bits).
#include "rw/physics/world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <numbers>
#include <thread>
#include <vector>

#include "rw/core/flow_field.h"
#include "test_flows.h"

namespace rw::physics {
namespace {

constexpr double kFrame = 1.0 / 17.19;  // UH-60A blade passage (s).

std::unique_ptr<World> MakeWorld(const WorldParams& p = {}) {
  std::string err;
  auto w = World::Create(p, &err);
  EXPECT_NE(w, nullptr) << err;
  return w;
}

ObjectSpec Box(const std::string& id, const Eigen::Vector3d& pos) {
  ObjectSpec s;
  s.object_id = id;
  s.dimensions = {0.6, 0.4, 0.5};
  s.mass_kg = 8.0;
  s.initial_position = pos;
  s.initial_orientation =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  return s;
}

TEST(World, RejectsBadParametersNamingTheField) {
  std::string err;
  WorldParams p;
  p.substeps_per_frame = 0;
  EXPECT_EQ(World::Create(p, &err), nullptr);
  EXPECT_NE(err.find("substeps_per_frame"), std::string::npos) << err;
  p = WorldParams{};
  p.erp = 1.5;
  EXPECT_EQ(World::Create(p, &err), nullptr);
  EXPECT_NE(err.find("erp"), std::string::npos) << err;
  p = WorldParams{};
  p.air_density_kg_m3 = std::nan("");
  EXPECT_EQ(World::Create(p, &err), nullptr);
  EXPECT_NE(err.find("air_density"), std::string::npos) << err;
  p = WorldParams{};
  p.ground_shield_gap_m = 0.0;
  EXPECT_EQ(World::Create(p, &err), nullptr);
  EXPECT_NE(err.find("ground_shield_gap_m"), std::string::npos) << err;
  for (double ca : {-0.1, 5.5}) {
    p = WorldParams{};
    p.added_mass_coefficient = ca;
    EXPECT_EQ(World::Create(p, &err), nullptr);
    EXPECT_NE(err.find("added_mass_coefficient"), std::string::npos) << err;
  }
  p = WorldParams{};
  p.ground.finite_deck = true;
  p.ground.deck_height_m = 1.0;
  p.ground.lower_ground_height_m = 0.5;  // Inside the 1 m thick deck.
  EXPECT_EQ(World::Create(p, &err), nullptr);
  EXPECT_NE(err.find("lower_ground_height_m"), std::string::npos) << err;
}

TEST(World, RejectsBadObjectsNamingObjectAndField) {
  auto world = MakeWorld();
  std::string err;
  ObjectSpec s = Box("b", {0, 0, 1});
  s.mass_kg = -1;
  EXPECT_FALSE(world->AddObject(s, &err).valid());
  EXPECT_NE(err.find("'b'"), std::string::npos) << err;
  EXPECT_NE(err.find("mass_kg"), std::string::npos) << err;
  s = Box("b", {0, 0, 1});
  s.restitution = 1.5;
  EXPECT_FALSE(world->AddObject(s, &err).valid());
  EXPECT_NE(err.find("restitution"), std::string::npos) << err;
  s = Box("b", {0, 0, 1});
  s.attached_to = "heli";
  EXPECT_FALSE(world->AddObject(s, &err).valid());
  EXPECT_NE(err.find("attached_to"), std::string::npos) << err;
  s = Box("b", {0, 0, 1});
  s.initial_orientation = Eigen::Quaterniond(2, 0, 0, 0);
  EXPECT_FALSE(world->AddObject(s, &err).valid());
  EXPECT_NE(err.find("initial_orientation"), std::string::npos) << err;
  s = Box("b", {0, 0, 1});
  s.dimensions.y() = 0;
  EXPECT_FALSE(world->AddObject(s, &err).valid());
  EXPECT_NE(err.find("dimensions"), std::string::npos) << err;
  ObjectSpec c;
  c.object_id = "c";
  c.shape = ShapeKind::kCable;
  c.dimensions = {0.2, 0, 3.0};
  c.cable_segments = 20;  // 0.15 m links, thinner than the 0.2 m diameter.
  EXPECT_FALSE(world->AddObject(c, &err).valid());
  EXPECT_NE(err.find("cable_segments"), std::string::npos) << err;
  EXPECT_TRUE(world->AddObject(Box("b", {0, 0, 1}), &err).valid()) << err;
  EXPECT_FALSE(world->AddObject(Box("b", {0, 0, 3}), &err).valid());
  EXPECT_NE(err.find("already in use"), std::string::npos) << err;
  EXPECT_EQ(world->object_count(), 1);
}

TEST(World, HandlesAreGenerational) {
  auto world = MakeWorld();
  std::string err;
  ObjectHandle a = world->AddObject(Box("a", {0, 0, 1}), &err);
  ObjectHandle b = world->AddObject(Box("b", {2, 0, 1}), &err);
  ASSERT_TRUE(a.valid() && b.valid());
  EXPECT_EQ(world->Find("b"), b);
  EXPECT_FALSE(world->Find("zzz").valid());
  EXPECT_TRUE(world->RemoveObject(a));
  EXPECT_FALSE(world->RemoveObject(a));  // Stale.
  ObjectPose p;
  EXPECT_FALSE(world->Pose(a, &p));
  EXPECT_EQ(world->Spec(a), nullptr);
  ObjectHandle c = world->AddObject(Box("c", {4, 0, 1}), &err);
  ASSERT_TRUE(c.valid());
  EXPECT_EQ(c.index, a.index);  // The slot is reused ...
  EXPECT_NE(c, a);              // ... with a new generation.
  EXPECT_FALSE(world->Pose(a, &p));
  EXPECT_TRUE(world->Pose(c, &p));
  EXPECT_FALSE(ObjectHandle{}.valid());
  std::vector<ObjectHandle> all;
  world->Handles(&all);
  EXPECT_EQ(all.size(), 2u);
  Eigen::Matrix3Xd nodes;
  EXPECT_FALSE(world->CableNodes(c, &nodes));  // Not a cable.
}

TEST(World, ExplodingBodyIsResetThenRemovedWithEvents) {
  WorldParams params;
  params.max_consecutive_resets = 3;
  auto world = MakeWorld(params);
  std::string err;
  ObjectHandle calm = world->AddObject(Box("calm", {-5, 0, 0.25}), &err);
  ObjectSpec s;
  s.object_id = "victim";
  s.shape = ShapeKind::kSphere;
  s.dimensions = {0.3, 0, 0};
  s.mass_kg = 0.01;
  s.initial_position = {5, 0, 2};
  ObjectHandle victim = world->AddObject(s, &err);
  ASSERT_TRUE(calm.valid() && victim.valid()) << err;
  // 1e5 m/s of "air" at x > 0: far above any physical speed bound.
  testing::RegionFlow flow(0.0, Eigen::Vector3d(1e5, 0, 0));
  std::vector<PhysicsEvent> events;
  world->Step(flow, kFrame);
  world->DrainEvents(&events);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].object_id, "victim");
  EXPECT_NE(events[0].message.find("speed"), std::string::npos) << events[0].message;
  EXPECT_NE(events[0].message.find("reset"), std::string::npos) << events[0].message;
  ObjectPose p;
  ASSERT_TRUE(world->Pose(victim, &p));
  // Reset to its state at the start of the frame (where it was released).
  EXPECT_NEAR((p.position - s.initial_position).norm(), 0.0, 1e-12);
  EXPECT_TRUE(p.velocity.allFinite());
  for (int f = 0; f < 3; ++f) world->Step(flow, kFrame);
  events.clear();
  world->DrainEvents(&events);
  ASSERT_EQ(events.size(), 3u);
  EXPECT_NE(events.back().message.find("removed"), std::string::npos) << events.back().message;
  EXPECT_FALSE(world->Pose(victim, &p));
  EXPECT_EQ(world->object_count(), 1);
  // The frame went on for the other object.
  EXPECT_TRUE(world->Pose(calm, &p));
  EXPECT_TRUE(p.position.allFinite());
  EXPECT_EQ(world->frames(), 4);
}

TEST(World, NonFiniteAirIsReportedAndIgnored) {
  auto world = MakeWorld();
  std::string err;
  ObjectSpec s;
  s.object_id = "ball";
  s.shape = ShapeKind::kSphere;
  s.dimensions = {0.2, 0, 0};
  s.initial_position = {5, 0, 10};
  ObjectHandle h = world->AddObject(s, &err);
  ASSERT_TRUE(h.valid()) << err;
  testing::RegionFlow flow(0.0, Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 0, 0));
  for (int f = 0; f < 5; ++f) world->Step(flow, kFrame);
  std::vector<PhysicsEvent> events;
  world->DrainEvents(&events);
  // One event when the air turns bad (not one per frame).
  ASSERT_EQ(events.size(), 1u);
  EXPECT_NE(events[0].message.find("non-finite air"), std::string::npos);
  ObjectPose p;
  world->Pose(h, &p);
  // No aerodynamic load: it fell under gravity less its buoyancy (which
  // needs no flow sample) with the added mass's inertia, v = -g (m - rho V)
  // / (m + C_a rho V) t (semi-implicit Euler is exact for constant
  // acceleration velocities).
  const double volume = 4.0 / 3.0 * std::numbers::pi * 0.2 * 0.2 * 0.2;
  const double ca = WorldParams{}.added_mass_coefficient;
  const double g_net =
      9.80665 * (s.mass_kg - 1.225 * volume) / (s.mass_kg + ca * 1.225 * volume);
  EXPECT_NEAR(p.velocity.z(), -g_net * world->time_s(), 1e-9);
}

TEST(World, AirDensitySetsTheAddedMassOfBodiesOldAndNew) {
  // A light bulky sphere (2 kg, r = 0.5 m: rho V = 0.64 kg at 1.225 kg/m^3)
  // falls from rest in non-finite air (no aerodynamic load, only gravity and
  // buoyancy) at g (m - rho V) / (m + C_a rho V), both terms at the density
  // set last, whether it was set before or after the body was added. Had
  // the added mass kept the old density it would fall 14 % faster; the
  // 1e-9 m/s tolerance is round-off (semi-implicit Euler is exact here).
  const double rho = 2.0 * 1.225, r = 0.5, m = 2.0;
  const double volume = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const WorldParams params;
  const double g_net = params.gravity_m_s2 * (m - rho * volume) /
                       (m + params.added_mass_coefficient * rho * volume);
  ObjectSpec s;
  s.object_id = "ball";
  s.shape = ShapeKind::kSphere;
  s.dimensions = {r, 0, 0};
  s.mass_kg = m;
  s.initial_position = {5, 0, 10};
  testing::RegionFlow flow(0.0, Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 0, 0));
  for (bool before : {true, false}) {
    auto world = MakeWorld(params);
    std::string err;
    if (before) world->set_air_density(rho);
    ObjectHandle h = world->AddObject(s, &err);
    ASSERT_TRUE(h.valid()) << err;
    if (!before) world->set_air_density(rho);
    for (int f = 0; f < 3; ++f) world->Step(flow, kFrame);
    ObjectPose p;
    world->Pose(h, &p);
    EXPECT_NEAR(p.velocity.z(), -g_net * world->time_s(), 1e-9) << "set before: " << before;
  }
}

// Steps a scene with boxes that fall on each other and a cable in a shear
// flow and returns every pose component and cable node.
std::vector<double> RunScene(int frames) {
  auto world = MakeWorld();
  std::string err;
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(world->AddObject(Box("box" + std::to_string(i), {0.2 * i, 0.1 * i, 0.4 + 0.7 * i}), &err).valid())
        << err;
  }
  world->SetHook("heli", {3, 0, 6}, {0.5, 0, 0});
  ObjectSpec c;
  c.object_id = "cable";
  c.shape = ShapeKind::kCable;
  c.dimensions = {0.02, 0, 3.0};
  c.mass_kg = 2.0;
  c.attached_to = "heli";
  EXPECT_TRUE(world->AddObject(c, &err).valid()) << err;
  testing::ShearFlow flow(2.0);
  std::vector<double> out;
  std::vector<ObjectHandle> handles;
  Eigen::Matrix3Xd nodes;
  for (int f = 0; f < frames; ++f) {
    world->SetHook("heli", Eigen::Vector3d(3 + 0.5 * world->time_s(), 0, 6), {0.5, 0, 0});
    world->Step(flow, kFrame);
  }
  world->Handles(&handles);
  for (ObjectHandle h : handles) {
    ObjectPose p;
    world->Pose(h, &p);
    out.insert(out.end(), {p.position.x(), p.position.y(), p.position.z(), p.orientation.w(),
                           p.orientation.x(), p.orientation.y(), p.orientation.z(),
                           p.velocity.x(), p.velocity.y(), p.velocity.z()});
    if (world->CableNodes(h, &nodes)) out.insert(out.end(), nodes.data(), nodes.data() + nodes.size());
  }
  return out;
}

TEST(World, DeterministicSameInputsSameBits) {
  const std::vector<double> a = RunScene(60);
  const std::vector<double> b = RunScene(60);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
}

TEST(World, WorldsOnTwoThreadsGiveTheSerialBits) {
  // Same inputs, same bits, whether the worlds run one after another or at
  // the same time on two threads.
  const std::vector<double> serial = RunScene(40);
  std::vector<double> a, b;
  std::thread ta([&] { a = RunScene(40); });
  std::thread tb([&] { b = RunScene(40); });
  ta.join();
  tb.join();
  ASSERT_EQ(a.size(), serial.size());
  ASSERT_EQ(b.size(), serial.size());
  EXPECT_EQ(std::memcmp(a.data(), serial.data(), a.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(b.data(), serial.data(), b.size() * sizeof(double)), 0);
}

TEST(World, SnapshotRestoreReplaysBitIdentically) {
  auto world = MakeWorld();
  std::string err;
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(world->AddObject(Box("box" + std::to_string(i), {0.1 * i, 0, 0.4 + 0.7 * i}), &err).valid());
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
    ASSERT_TRUE(world->RestoreState(snap, &err)) << err;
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
  world->AddObject(Box("extra", {5, 5, 1}), &err);
  EXPECT_FALSE(world->RestoreState(snap, &err));
  EXPECT_NE(err.find("different object set"), std::string::npos);
}

// A gusting, sheared wind u_x = gust sin(2 pi t / period) + shear z (m/s),
// at the time t (s) the caller sets before each step.
class GustFlow final : public core::FlowField {
 public:
  GustFlow(double gust_m_s, double period_s, double shear_per_s)
      : gust_(gust_m_s), omega_(2.0 * std::numbers::pi / period_s), shear_(shear_per_s) {}
  void Velocity(const Eigen::Ref<const Eigen::Matrix3Xd>& points,
                Eigen::Ref<Eigen::Matrix3Xd> velocities) override {
    velocities.setZero();
    velocities.row(0) = shear_ * points.row(2);
    velocities.row(0).array() += gust_ * std::sin(omega_ * t);
  }
  double t = 0.0;  // Time (s) of the next evaluation.

 private:
  double gust_, omega_, shear_;
};

// The pressure-gradient force differences the air at each body's centre
// between frames, so the last sample and its time are state: a snapshot
// must carry them. In a gusting wind (Du/Dt up to 4 m/s x 2 pi / 0.5 s =
// 50 m/s^2 on 0.2 kg of displaced air: 10 N on a 1 kg box) a replay from a
// snapshot restored into a fresh world with the same objects (which never
// sampled the air) must give the bits of a replay in the world that saved
// it, and both must match the uninterrupted run.
TEST(World, SnapshotCarriesThePressureGradientState) {
  GustFlow flow(4.0, 0.5, 1.0);
  auto make = [](bool pressure_gradient) {
    WorldParams p;
    p.pressure_gradient_force = pressure_gradient;
    auto w = MakeWorld(p);
    std::string err;
    for (int i = 0; i < 3; ++i) {
      ObjectSpec s = Box("box" + std::to_string(i), {1.5 * i, 0, 0.5 + 0.8 * i});
      s.dimensions = {0.3, 0.6, 0.9};  // 0.16 m^3: 0.2 kg of air.
      s.mass_kg = 1.0;
      EXPECT_TRUE(w->AddObject(s, &err).valid()) << err;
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
  std::string err;
  auto world = make(true);
  run(*world, 10);
  WorldSnapshot snap;
  world->SaveState(&snap);
  run(*world, 20);
  const std::vector<double> uninterrupted = collect(*world);
  ASSERT_TRUE(world->RestoreState(snap, &err)) << err;
  run(*world, 20);
  const std::vector<double> replay = collect(*world);
  auto fresh = make(true);
  ASSERT_TRUE(fresh->RestoreState(snap, &err)) << err;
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

// Adding and removing another object mid-run relays out the flow batch
// (panel points first, then every body's 7 pressure-gradient probes), which
// moves a body's probes to other columns: its pressure-gradient state (the
// last air sample, kept per object) and hence its motion in a gusting wind
// must not change by a bit, the other object being far away (no contact)
// and the test flow pointwise.
TEST(World, AddingAndRemovingAnObjectLeavesAnotherBodysMotion) {
  GustFlow flow(4.0, 0.5, 1.0);
  auto run = [&](bool with_other) {
    auto w = MakeWorld();
    std::string err;
    ObjectSpec s = Box("box", {0, 0, 0.5});
    s.dimensions = {0.3, 0.6, 0.9};  // 0.2 kg of air on a 1 kg box: Du/Dt matters.
    s.mass_kg = 1.0;
    const ObjectHandle h = w->AddObject(s, &err);
    EXPECT_TRUE(h.valid()) << err;
    ObjectHandle other;
    for (int f = 0; f < 30; ++f) {
      if (with_other && f == 10) {
        other = w->AddObject(Box("other", {20, 0, 0.5}), &err);
        EXPECT_TRUE(other.valid()) << err;
      }
      if (with_other && f == 20) {
        EXPECT_TRUE(w->RemoveObject(other));
      }
      flow.t = w->time_s();
      w->Step(flow, kFrame);
    }
    ObjectPose p;
    w->Pose(h, &p);
    return std::vector<double>{p.position.x(), p.position.y(), p.position.z(),
                               p.orientation.w(), p.orientation.x(), p.orientation.y(),
                               p.orientation.z(), p.velocity.x(), p.velocity.y(),
                               p.velocity.z()};
  };
  const std::vector<double> alone = run(false), accompanied = run(true);
  EXPECT_EQ(std::memcmp(alone.data(), accompanied.data(), alone.size() * sizeof(double)), 0);
  // The box did move (the comparison is not of two boxes at rest).
  EXPECT_GT(std::abs(alone[0]), 0.01);
}

TEST(World, TwoWorldsCoexist) {
  // ODE is initialized once; worlds are independent.
  auto w1 = MakeWorld();
  auto w2 = MakeWorld();
  std::string err;
  ObjectHandle h1 = w1->AddObject(Box("a", {0, 0, 5}), &err);
  ObjectHandle h2 = w2->AddObject(Box("a", {0, 0, 5}), &err);
  core::UniformFlow still({0, 0, 0});
  for (int f = 0; f < 5; ++f) w1->Step(still, kFrame);
  ObjectPose p1, p2;
  w1->Pose(h1, &p1);
  w2->Pose(h2, &p2);
  EXPECT_LT(p1.position.z(), 5.0);
  EXPECT_EQ(p2.position.z(), 5.0);
  w1.reset();
  w2->Step(still, kFrame);
  w2->Pose(h2, &p2);
  EXPECT_LT(p2.position.z(), 5.0);
}

}  // namespace
}  // namespace rw::physics
