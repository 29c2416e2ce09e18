// Simple analytic flow fields for the physics tests.
#ifndef RW_TESTS_PHYSICS_TEST_FLOWS_H_
#define RW_TESTS_PHYSICS_TEST_FLOWS_H_

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <numbers>

#include "rw/core/flow_field.h"

namespace rw::physics::testing {

// A linear shear u_x = rate * z (m/s, z in m), no other components.
class ShearFlow final : public core::FlowField {
 public:
  explicit ShearFlow(double rate_per_s) : rate_(rate_per_s) {}
  void Velocity(const Eigen::Ref<const Eigen::Matrix3Xd>& points,
                Eigen::Ref<Eigen::Matrix3Xd> velocities) override {
    velocities.setZero();
    velocities.row(0) = rate_ * points.row(2);
  }

 private:
  double rate_;
};

// Returns `value` for points with x > x_min and zero elsewhere (injects NaN
// or absurd speeds into one region).
class RegionFlow final : public core::FlowField {
 public:
  RegionFlow(double x_min, const Eigen::Vector3d& value) : x_min_(x_min), value_(value) {}
  void Velocity(const Eigen::Ref<const Eigen::Matrix3Xd>& points,
                Eigen::Ref<Eigen::Matrix3Xd> velocities) override {
    for (Eigen::Index j = 0; j < points.cols(); ++j) {
      velocities.col(j) = points(0, j) > x_min_ ? value_ : Eigen::Vector3d::Zero();
    }
  }

 private:
  double x_min_;
  Eigen::Vector3d value_;
};

// Counts how often it is evaluated and how many points it was asked for.
class CountingFlow final : public core::FlowField {
 public:
  explicit CountingFlow(const Eigen::Vector3d& v) : v_(v) {}
  void Velocity(const Eigen::Ref<const Eigen::Matrix3Xd>& points,
                Eigen::Ref<Eigen::Matrix3Xd> velocities) override {
    ++calls;
    last_points = static_cast<int>(points.cols());
    velocities.colwise() = v_;
  }
  int calls = 0;
  int last_points = 0;

 private:
  Eigen::Vector3d v_;
};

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

}  // namespace rw::physics::testing

#endif  // RW_TESTS_PHYSICS_TEST_FLOWS_H_
