// The wake's model and state (rw/core/wake.h): WakeModel::Create from the
// aircraft and the validated parameters, the state's storage and accessors,
// the segment set of a state and the wake length estimate. The step and its
// parts: wake_internal.h.
#include "rw/core/wake.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "wake_internal.h"

namespace rw::core {
namespace {

constexpr double kPi = std::numbers::pi;

}  // namespace

double HoverInducedVelocity(double thrust_n, double radius_m, double rho_kg_m3) {
  return std::sqrt(std::max(thrust_n, 0.0) / (2.0 * rho_kg_m3 * kPi * radius_m * radius_m));
}

double BoundCirculation(double thrust_n, double rho_kg_m3, int blade_count,
                        double omega_rad_s, double radius_m) {
  return 2.0 * thrust_n / (rho_kg_m3 * blade_count * omega_rad_s * radius_m * radius_m);
}

Result<std::unique_ptr<WakeModel>> WakeModel::Create(std::vector<AircraftType> aircraft,
                                                     const WakeParams& params) {
  auto fail = [](std::string msg) { return Status::Error(std::move(msg)); };
  if (aircraft.empty()) return fail("wake model: no aircraft");
  if (Status st = internal::ValidateWakeParams(params); !st.ok()) return st;

  std::unique_ptr<WakeModel> m(new WakeModel());
  m->aircraft_ = std::move(aircraft);
  m->params_ = params;
  double omega_max = 0.0, omega_min = 1e300;
  for (std::size_t a = 0; a < m->aircraft_.size(); ++a) {
    const AircraftType& t = m->aircraft_[a];
    if (t.rotors.empty()) return fail("wake model: aircraft type '" + t.name + "' has no rotor");
    for (const RotorSpec& r : t.rotors) {
      if (!(r.radius_m > 0.0) || r.blade_count < 1 || !(r.rotor_speed_rad_s > 0.0) ||
          !(r.shaft_axis.norm() > 0.0) || !(r.root_cutout >= 0.0 && r.root_cutout < 1.0))
        return fail("wake model: rotor '" + r.name + "' of '" + t.name + "' is invalid");
      omega_max = std::max(omega_max, r.rotor_speed_rad_s);
      omega_min = std::min(omega_min, r.rotor_speed_rad_s);
    }
  }
  for (std::size_t a = 0; a < m->aircraft_.size(); ++a) {
    for (const RotorSpec& r : m->aircraft_[a].rotors) {
      Rotor rot;
      rot.aircraft = static_cast<int>(a);
      rot.spec = &r;
      rot.initial_core_radius_m = std::max(params.min_initial_core_radius_m,
                                           params.initial_core_radius_chords * r.chord_m);
      const int ri = static_cast<int>(m->rotors_.size());
      m->rotors_.push_back(rot);
      for (int b = 0; b < r.blade_count; ++b) {
        m->filaments_.push_back({ri, b, false});
        if (params.root_trailer) m->filaments_.push_back({ri, b, true});
      }
    }
  }
  m->time_step_s_ = params.azimuth_step_rad / omega_max;
  // The slowest rotor sets the count so that every rotor keeps >= turns.
  const double steps_per_turn = 2.0 * kPi / (omega_min * m->time_step_s_);
  m->segments_per_filament_ = std::max(2, static_cast<int>(std::ceil(params.turns * steps_per_turn)));
  // Coarsening starts at a node index of at least 1 (node 0 sits on the
  // blade); off: beyond the oldest node.
  const int never = m->segments_per_filament_ + 1;
  m->coarse2_node_ = internal::FirstNode(params.coarse2_turns, steps_per_turn, never);
  m->coarse4_node_ = internal::FirstNode(params.coarse4_turns, steps_per_turn, never);
  m->multirate_node_ = params.multirate_steps > 1 && params.release_steps_per_convection_step > 1
                           ? std::clamp(static_cast<int>(std::lround(params.multirate_turns * steps_per_turn)), 1, never)
                           : never;
  m->old_source_node_ = params.old_source_turns > 0.0 && params.release_steps_per_convection_step > 1
                            ? internal::FirstNode(params.old_source_turns, steps_per_turn, never)
                            : never;
  // Merged filaments (wake_merge.cc).
  internal::PlanMerges(*m, steps_per_turn, never, &m->merges_, &m->end_node_);
  return m;
}

WakeInputs WakeModel::DefaultInputs() const {
  WakeInputs in;
  in.aircraft.assign(aircraft_.size(), AircraftPose{});
  for (const Rotor& r : rotors_) {
    in.thrust_n.push_back(r.spec->thrust_share * aircraft_[r.aircraft].default_gross_weight_n);
    in.rotor_speed_rad_s.push_back(r.spec->rotor_speed_rad_s);
  }
  return in;
}

std::unique_ptr<WakeState> WakeModel::NewState() const {
  std::unique_ptr<WakeState> state(new WakeState());
  internal::WakeData& s = *state->data_;
  s.filament_count = filament_count();
  s.stride = segments_per_filament_ + 1;
  const int slots = s.filament_count * s.stride;
  s.nodes.setZero(3, slots);
  s.birth_gamma.setZero(slots);
  s.age.setZero(slots);
  s.decay.setOnes(slots);
  s.ref_radius.setZero(slots);
  s.origin.setZero(3, slots);
  s.merged_gamma.setZero(slots);
  s.vel.setZero(3, slots);
  s.vel_pred.setZero(3, slots);
  s.pos_pred.setZero(3, slots);
  // Frame steps also evaluate up to K - 1 young markers per filament.
  const int k = params_.release_steps_per_convection_step;
  const int young = k > 1 ? s.filament_count * k : 0;
  s.free_pts.setZero(3, slots + young);
  s.free_vel.setZero(3, slots + young);
  s.tips.setZero(3, s.filament_count);
  s.young_release.setZero(3, young);
  s.young_origin.setZero(3, young);
  s.young_vel0.setZero(3, young);
  s.young_nodes.setZero(3, young);
  s.stage_nodes.setZero(3, k > 1 ? slots : 0);
  s.held_vel.setZero(3, params_.multirate_steps > 1 && k > 1 ? slots : 0);
  // Multirate old sources: per-slot held velocities and rates, the two
  // stages' old-source velocities, the points evaluated against the old
  // sources on held steps (markers and young markers), and the old set.
  const int old_slots = old_source_node_ <= segments_per_filament_ ? slots : 0;
  s.old_vel.setZero(3, old_slots);
  s.old_rate.setZero(3, old_slots);
  s.old_pred.setZero(3, old_slots);
  s.old_corr.setZero(3, old_slots);
  s.old_free.setZero(3, old_slots > 0 ? slots + young : 0);
  s.fresh_pts.setZero(3, old_slots > 0 ? slots + young : 0);
  s.fresh_vel.setZero(3, old_slots > 0 ? slots + young : 0);
  s.kept_nodes.reserve(segments_per_filament_ + 1);
  const int bound = params_.root_trailer ? filament_count() : 0;
  s.segments.Reserve(2 * (filament_count() * (segments_per_filament_ + 1) + bound));
  // A filament's stage segments: its young and existing ones, the bound
  // vortex of a root trailer, and their images.
  s.filament_segments.resize(k > 1 ? filament_count() : 0);
  for (SegmentSet& f : s.filament_segments) f.Reserve(2 * (segments_per_filament_ + 2));
  if (old_slots > 0) {
    s.old_segments.Reserve(2 * (filament_count() * (segments_per_filament_ + 1) + bound));
    s.filament_old_segments.resize(filament_count());
    for (SegmentSet& f : s.filament_old_segments) f.Reserve(2 * (segments_per_filament_ + 2));
  }
  s.azimuth.assign(rotors_.size(), 0.0);
  s.gamma_bound.assign(rotors_.size(), 0.0);
  s.omega.assign(rotors_.size(), 0.0);
  s.poses.assign(aircraft_.size(), AircraftPose{});
  return state;
}

WakeState::WakeState() : data_(std::make_unique<internal::WakeData>()) {}
WakeState::WakeState(const WakeState& other)
    : data_(std::make_unique<internal::WakeData>(*other.data_)) {}
WakeState& WakeState::operator=(const WakeState& other) {
  if (this != &other) *data_ = *other.data_;
  return *this;
}
WakeState::~WakeState() = default;

double WakeState::time_s() const { return data_->time_s; }
long long WakeState::steps() const { return data_->steps; }
int WakeState::live_segments_per_filament() const { return data_->live; }
int WakeState::segment_count() const { return data_->live * data_->filament_count; }
Eigen::Vector3d WakeState::Node(int f, int k) const { return data_->nodes.col(data_->Slot(f, k)); }
double WakeState::NodeAge(int f, int k) const { return data_->age[data_->Slot(f, k)]; }
double WakeState::azimuth(int r) const { return data_->azimuth[r]; }
double WakeState::bound_circulation(int r) const { return data_->gamma_bound[r]; }
long long WakeState::nonfinite_nodes() const { return data_->nonfinite_nodes; }
long long WakeState::cut_segments() const { return data_->cut_segments; }
const WakeEnvironment& WakeState::environment() const { return data_->env; }
long long WakeState::old_source_refreshes() const { return data_->old_refreshes; }
double WakeState::old_source_achieved_error() const { return data_->old_error; }

void WakeSegmentProperties(const WakeModel& model, const WakeState& state, int f, int k,
                           double* gamma, double* core_radius) {
  internal::Segment(model, *state.data_, f, k, gamma, core_radius);
}

void BuildWakeSegments(const WakeModel& model, const WakeState& state, SegmentSet* segments) {
  const int bound = model.params().root_trailer ? model.filament_count() : 0;
  const int need = 2 * (model.filament_count() * (model.segments_per_filament() + 1) + bound);
  if (segments->capacity() < need) segments->Reserve(need);
  internal::Build(model, *state.data_, state.data_->nodes, nullptr, segments);
}

double TurnsToReach(const RotorSpec& rotor, const WakeParams& params, double hub_height_m,
                    double v_h_m_s, double reach_m) {
  // Vortices descend to the ground at about v_h, then roll outward at about
  // half the local outwash, ~0.5 v_h out to the start of the wall jet
  // (r1 = 1.5 R), slowing as (r1 / r)^n beyond.
  const double r = rotor.radius_m;
  (void)params;
  const double n = 1.1;  // Measured wall-jet decay exponent (Poreh et al.).
  const double v = 0.5 * v_h_m_s;
  const double r1 = 1.5 * r;
  double t = std::max(hub_height_m, 0.0) / v_h_m_s;
  if (reach_m > r) t += (std::min(reach_m, r1) - r) / v;
  if (reach_m > r1)
    t += (std::pow(reach_m, n + 1.0) - std::pow(r1, n + 1.0)) / ((n + 1.0) * std::pow(r1, n) * v);
  return t * rotor.rotor_speed_rad_s / (2.0 * kPi) + params.fade_turns + 1.0;
}

WakeFlowField::WakeFlowField(const WakeModel& model, const WakeState& state,
                             InducedVelocityEvaluator& evaluator)
    : model_(model), state_(state), evaluator_(evaluator) {
  Refresh();
}

void WakeFlowField::Refresh() { BuildWakeSegments(model_, state_, &segments_); }

void WakeFlowField::Velocity(const Eigen::Ref<const Eigen::Matrix3Xd>& points,
                             Eigen::Ref<Eigen::Matrix3Xd> velocities) {
  evaluator_.Evaluate(segments_, model_.params().core_model, points, velocities);
  velocities.colwise() += state_.environment().Freestream();
}
}  // namespace rw::core
