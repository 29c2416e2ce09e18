// ValidateObjectSpec's bounds on dimensions and mass (physics/src/object_spec.cc).
// Regression (tests/fuzz, input_samples): an object_spec whose cable
// diameter was 7e-304 m passed validation, and ODE aborted the daemon in
// dBodySetMass because the link's inertia underflowed to 0. The bounds
// [1e-3, 1e3] m and [1e-3, 1e6] kg reject such specs with a message, and
// the bodies at the bounds themselves must still be created (ODE's mass
// check passes: inertia of order m L^2 stays far from under- and overflow).
#include "rw/physics/object_spec.h"

#include <gtest/gtest.h>

#include <string>

#include "physics/test_world.h"

namespace rw::physics {
namespace {

using testing::AddOrFail;
using testing::Box;
using testing::MakeWorld;

ObjectSpec Cable(const std::string& id, double diameter, double length, double mass, int segments) {
  ObjectSpec s;
  s.object_id = id;
  s.shape = ShapeKind::kCable;
  s.dimensions = {diameter, 0.0, length};
  s.mass_kg = mass;
  s.cable_segments = segments;
  s.initial_position = {0.0, 0.0, length + 1.0};
  return s;
}

void ExpectRejectedNaming(const ObjectSpec& spec, const std::string& field) {
  const core::Status s = ValidateObjectSpec(spec);
  ASSERT_FALSE(s.ok()) << spec.object_id;
  EXPECT_NE(s.message().find(field), std::string::npos) << s.message();
}

TEST(ObjectSpecTest, TheFuzzedCableDiameterIsRejected) {
  ObjectSpec c = Cable("cable-1", 7.172641286738606e-304, 10.0, 5.0, 10);
  ExpectRejectedNaming(c, "dimensions[0] (cable diameter)");
}

TEST(ObjectSpecTest, DimensionsAndMassOutsideTheBoundsAreRejected) {
  ObjectSpec b = Box("tiny", {0, 0, 1});
  b.dimensions = {1e-200, 0.5, 0.5};
  ExpectRejectedNaming(b, "dimensions[0] (box x edge)");
  b.dimensions = {0.5, 0.5, 2e3};
  ExpectRejectedNaming(b, "dimensions[2] (box z edge)");
  b = Box("light", {0, 0, 1});
  b.mass_kg = 1e-300;
  ExpectRejectedNaming(b, "mass_kg");
  b.mass_kg = 1e300;
  ExpectRejectedNaming(b, "mass_kg");
  ObjectSpec sphere = Box("ball", {0, 0, 1});
  sphere.shape = ShapeKind::kSphere;
  sphere.dimensions = {5e-4, 0, 0};
  ExpectRejectedNaming(sphere, "dimensions[0] (sphere radius)");
}

TEST(ObjectSpecTest, BodiesAtTheBoundsAreAcceptedAndCreated) {
  auto world = MakeWorld();
  ASSERT_NE(world, nullptr);
  ObjectSpec small = Box("small", {0, 0, 1});
  small.dimensions = {1e-3, 1e-3, 1e-3};
  small.mass_kg = 1e-3;
  ObjectSpec large = Box("large", {2000, 0, 600});
  large.dimensions = {1e3, 1e3, 1e3};
  large.mass_kg = 1e6;
  // The lightest, thinnest cable: 200 links of 5e-6 kg, 1e-3 m wide, 5e-3 m long.
  ObjectSpec wire = Cable("wire", 1e-3, 1.0, 1e-3, 200);
  ObjectSpec capsule = Box("pill", {-5, 0, 1});
  capsule.shape = ShapeKind::kCapsule;
  capsule.dimensions = {1e-3, 0, 2e-3};  // Length exactly 2 radii: a sphere.
  capsule.mass_kg = 1e-3;
  for (const ObjectSpec& s : {small, large, wire, capsule}) {
    EXPECT_TRUE(ValidateObjectSpec(s).ok()) << ValidateObjectSpec(s).message();
    EXPECT_TRUE(AddOrFail(*world, s).valid()) << s.object_id;
  }
}

}  // namespace
}  // namespace rw::physics
