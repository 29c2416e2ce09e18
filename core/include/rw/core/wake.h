// The free-vortex wake of every rotor at a site: tip-vortex filaments made of
// straight segments, released at the blade tips each azimuth step, with a
// viscous core that grows with age, mirrored in the ground/deck plane,
// convected by the freestream and the total induced velocity (second-order
// predictor-corrector), faded out over the oldest turn, and decaying as they
// spread along the ground as a wall jet.
//
// Model / state split (STYLE.md): WakeModel is built once from the aircraft
// types and parameters and is immutable (thread safe to read); WakeState is
// allocated once by WakeModel::NewState and reused every step (not thread
// safe). All quantities SI, positions in the site frame (z up).
#ifndef RW_CORE_WAKE_H_
#define RW_CORE_WAKE_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "rw/core/aircraft_type.h"
#include "rw/core/flow_field.h"
#include "rw/core/induced_velocity.h"
#include "rw/core/parallel.h"
#include "rw/core/segments.h"
#include "rw/core/status.h"
#include "rw/core/vortex_core.h"

namespace rw::core {

// Numerical and model parameters of the wake, with documented defaults.
struct WakeParams {
  // Azimuth step of the fastest rotor (rad): one segment per blade per step.
  // Default 18 deg = 20 segments per turn (the seed case).
  double azimuth_step_rad = 2.0 * 3.14159265358979323846 / 20.0;
  // Number of wake turns kept behind each blade (the seed case keeps 5; in
  // ground effect the served region needs more, see TurnsToReach).
  double turns = 5.0;
  // Number of the oldest turns over which circulation fades linearly to 0,
  // so that the truncation leaves no spurious end vortex.
  double fade_turns = 1.0;
  // Vortex core model.
  CoreModel core_model = CoreModel::kVatistas2;
  // Initial core radius as a fraction of the blade chord (r_c0 = f c).
  double initial_core_radius_chords = 0.1;
  // Minimum initial core radius (m), used when the chord is unknown.
  double min_initial_core_radius_m = 0.02;
  // Eddy-viscosity factor delta of Squire's core growth; <= 0 selects the
  // Ramasamy-Leishman law delta = 1 + a1 Gamma / nu with a1 below.
  double eddy_viscosity_delta = 0.0;
  // Ramasamy-Leishman coefficient a1 (PHYSICS.md: 6.5e-5 .. 2e-4).
  double ramasamy_leishman_a1 = 1.0e-4;
  // Kinematic viscosity of air (m^2/s), sea level ISA.
  double kinematic_viscosity_m2_s = 1.46e-5;
  // Mirror the wake in the ground/deck plane (method of images).
  bool ground_plane = true;
  // Release an inboard (root) trailer of opposite sign at the root cut-out,
  // closed by the bound vortex along the blade.
  bool root_trailer = false;
  // Wall-jet decay exponent m_w: a segment within ground_layer_height_radii
  // x R of the plane keeps Gamma = Gamma_0 min(1, (r_0 / r)^(2 m_w)) as the
  // ring it belongs to spreads from r_0 to r. A vortex-sheet estimate gives
  // an outwash U_max ~ r^-m_w; the free wake decays faster than that
  // estimate (decayed vortices also slow down and lift off), and m_w = 0.95
  // reproduces the measured wall-jet decay U_max ~ r^-1.1 (Poreh, Tsuei &
  // Cermak 1967) between 2 R and 5 R for the UH-60A at 25 ft (see wake.cc
  // and the README). 0 disables the decay.
  double wall_jet_decay_exponent = 0.95;
  // Height of the ground layer in which the decay acts, in rotor radii.
  double ground_layer_height_radii = 0.5;
  // Smallest height (m) of a marker above the plane: markers that a time step
  // would push below it are put back (guards the inviscid image collapse).
  double min_height_above_plane_m = 0.05;
  // Over-stretch cut (dimensionless): the filament is read in pieces of
  // consecutive segments released within stretch_window_rad of blade
  // azimuth; a piece whose end-to-end chord is longer than max_stretch x
  // (r + R) x its azimuth extent, r the distance of the chord's midpoint
  // from its ring's centre, R the rotor radius, loses the circulation of all
  // its segments for good. A ring spreading to radius r has a chord of about
  // r x that extent, so this only cuts pieces whose ends have been torn
  // apart (e.g. one end re-ingested by the rotor while the other rolled out
  // along the ground), which the straight-segment discretization can no
  // longer represent. 0 disables the cut.
  double max_stretch = 2.0;
  // Azimuth extent of the pieces the over-stretch cut measures (rad), in
  // [0, 2 pi], rounded to a whole number (>= 1) of azimuth steps. Default
  // 36 deg (two default azimuth steps): the outcome then converges as the
  // azimuth step is refined (UH-60A at 25 ft, one convection step per
  // frame, last 4 s of 14 s: 0.09 / 0.08 / 0.3 % of the circulation
  // released then is cut at 18 / 9 / 4.5 deg, and the outwash agrees;
  // tests/core/wake_convergence_test.cc). A window of one azimuth step or
  // less (e.g. 0) cuts single segments longer than max_stretch x (r + R) x
  // the azimuth step, a criterion that does not converge (3.2 / 18.9 / 65 %:
  // a finer filament grows kinks between neighbouring markers that lengthen
  // single segments without tearing the filament apart). With azimuth steps
  // of 30 and 36 deg the default window is one step.
  double stretch_window_rad = 2.0 * 3.14159265358979323846 / 10.0;
  // Release steps (azimuth steps) covered by one convection step, in
  // [1, 64]. 1 (default): every azimuth step is one Heun step (two
  // evaluations of all markers). K > 1 ("frame step"): one Heun step covers
  // up to K release steps (a StepWake interval of n release steps takes
  // ceil(n / K) evenly split steps), while markers are still released every
  // azimuth step at the blade tip of their own release time and convected
  // only for their remaining time; their first velocity comes from the wake
  // extrapolated to their release time (see wake.cc). With the UH-60A at
  // 17.2 Hz frames a K of 5 gives one convection step per frame: 2 large
  // evaluations instead of 10. Clamped to the segments per filament. With
  // K > 1 segments of exactly zero circulation (cut, silenced) are also left
  // out of every segment set (they induce nothing).
  int release_steps_per_convection_step = 1;
  // Coarser far wake (0: off, the default). Beyond coarse2_turns of age the
  // filament is represented by every second marker, beyond coarse4_turns by
  // every fourth (and always by its oldest marker): consecutive segments
  // between two kept markers act as one straight segment carrying their
  // arc-length mean circulation and core radius (so that the integral of
  // circulation along the filament is conserved), and only the kept markers
  // are evaluated, the others moving with the velocity interpolated
  // linearly along the filament between their kept neighbours. Which
  // markers are kept is fixed by their release step (every second or fourth
  // release step), so a marker keeps its role as it ages. Every marker is
  // still stored, stepped, aged, decayed and cut as in the full wake; the
  // segment sets (self-induction and BuildWakeSegments) hold the merged
  // segments. Each in [0, 400] (beyond `turns`: inactive); coarse4_turns >=
  // coarse2_turns when both are set (coarse4 alone coarsens 4:1 from there).
  double coarse2_turns = 0.0;
  double coarse4_turns = 0.0;
  // With coarse2_turns / coarse4_turns: coarsen only the evaluated markers
  // (the targets of the self-induction) and keep every segment as a source
  // at full resolution (no merged chords); the skipped markers move with the
  // velocity of the cubic through the two kept markers on either side along
  // the filament. Off by default (false: sources and markers both coarsened).
  bool coarse_targets_only = false;
  // Multirate old wake (frame steps only, release_steps_per_convection_step
  // > 1; 1: off, the default). The markers older than multirate_turns are
  // evaluated only every multirate_steps-th convection step; in the steps
  // between they move with the velocity of their last evaluated step (the
  // mean of its predictor and corrector), while the younger markers are
  // evaluated every step in the wake of all segments at their current
  // positions. In [1, 16]; multirate_turns in [0, 400] (beyond turns: inactive).
  int multirate_steps = 1;
  double multirate_turns = 0.0;
  // Multirate old sources (frame steps only, release_steps_per_convection_step
  // > 1; 0: off, the default). The segments released more than
  // old_source_turns before a refresh step are the old sources: the
  // velocity they induce at every marker is evaluated on refresh steps only
  // and held per marker between refreshes (with old_source_extrapolate:
  // extrapolated linearly from the marker's last two refreshes), while the
  // younger segments are summed at every marker every step; markers released
  // since the last refresh get the old sources' velocity evaluated every
  // step. A segment keeps its class between refreshes (the split is by
  // release step), so no segment is missed or summed twice. Refresh steps
  // adapt: at each refresh the change of the old sources' velocity against
  // what was used (relative L2 over the markers, against their total
  // velocity) is the achieved error e of the interval n just held, and the
  // next interval is n (old_source_error / e)^(1/p) convection steps (p = 1
  // held, 2 extrapolated), at most 2 n and old_source_max_steps, at least 1.
  // old_source_turns in [0, 400] (beyond turns: inactive);
  // old_source_max_steps in [1, 64]; old_source_error in (0, 1]. Not
  // combined with multirate_steps > 1.
  double old_source_turns = 0.0;
  int old_source_max_steps = 8;
  double old_source_error = 1.0e-3;
  bool old_source_extrapolate = false;
  // With old_source_turns: a marker's own filament's old segments within
  // this many nodes of it (and their images) are summed every step, not
  // held (its local self-induction, which moves with the filament's own
  // kinks). 0 (default): held with the rest; 8 or 32 changed the achieved
  // error by < 2 % for 25 % (8) or 100 % (32) more CPU (core/README.md).
  // In [0, 64]; not combined with coarse2_turns / coarse4_turns.
  int old_source_local_nodes = 0;
  // Merged old filaments (0: off, the default). Beyond merge2_turns of age
  // the Nb tip filaments of a rotor are represented by Nb/2, beyond
  // merge4_turns by Nb/4 (a level applies to rotors whose blade count it
  // divides; root trailers merge among themselves the same way). At a
  // level, filament b (b mod 2L == L, L = 1 or 2) ends at the merge node e:
  // one connecting segment joins its node e to node e - d of the filament
  // of blade b - L (b + L for a clockwise rotor, modulo Nb): its marker at
  // the same azimuth, d = L x steps per turn / Nb release steps younger; and
  // from there on each segment k of the continuing filament also carries
  // the circulation the ended one had at the same azimuth (its segment
  // k + d), handed over as that segment reaches age e: so every node
  // balances its inflow and outflow as in the unmerged wake (Helmholtz).
  // The ended filament's older markers are no longer sources or evaluated
  // (they move with the freestream and carry no circulation). Each in [0,
  // 400] (beyond `turns`: inactive); merge4_turns >= merge2_turns when both
  // are set; not combined with coarse2_turns / coarse4_turns.
  double merge2_turns = 0.0;
  double merge4_turns = 0.0;
};

// The pose and motion of one aircraft (site frame).
struct AircraftPose {
  Eigen::Vector3d position{0.0, 0.0, 0.0};           // Aircraft reference point (m).
  Eigen::Quaterniond orientation{1.0, 0.0, 0.0, 0.0};  // Body to site rotation.
  Eigen::Vector3d velocity{0.0, 0.0, 0.0};           // Velocity of the reference point (m/s).
  Eigen::Vector3d angular_velocity{0.0, 0.0, 0.0};   // Body angular velocity in the site frame (rad/s).
};

// The site environment the wake lives in.
struct WakeEnvironment {
  Eigen::Vector3d wind{0.0, 0.0, 0.0};           // Wind (m/s, site frame), uniform.
  Eigen::Vector3d ship_velocity{0.0, 0.0, 0.0};  // Velocity of the site frame over the earth (m/s); zero on land.
  double air_density_kg_m3 = 1.225;              // Air density (kg/m^3).
  double deck_height_m = 0.0;                    // Height of the ground/deck plane above the datum (m).

  // Returns the air velocity relative to the site frame far from any rotor (m/s).
  Eigen::Vector3d Freestream() const { return wind - ship_velocity; }
};

// Per-step inputs: one pose per aircraft, thrust and speed per rotor.
struct WakeInputs {
  std::vector<AircraftPose> aircraft;  // Indexed like WakeModel::aircraft().
  std::vector<double> thrust_n;        // Per rotor (WakeModel rotor order), N.
  std::vector<double> rotor_speed_rad_s;  // Per rotor, rad/s.
  WakeEnvironment environment;
};

class WakeState;
namespace internal {
struct WakeData;  // core/src/wake_internal.h
}  // namespace internal

// The immutable wake model of all rotors of all aircraft at one site.
class WakeModel {
 public:
  // Builds a model, or returns an error naming the bad parameter or rotor.
  static Result<std::unique_ptr<WakeModel>> Create(std::vector<AircraftType> aircraft,
                                                   const WakeParams& params);

  // Returns inputs with each aircraft at position zero, every rotor at its
  // catalog speed and thrust = thrust_share x the type's default gross weight.
  WakeInputs DefaultInputs() const;

  // Allocates a state sized for this model (no wake yet: filaments grow from
  // the blade tips as the state is stepped).
  std::unique_ptr<WakeState> NewState() const;

  // Returns the aircraft types, in the order given to Create.
  const std::vector<AircraftType>& aircraft() const { return aircraft_; }
  // Returns the parameters.
  const WakeParams& params() const { return params_; }
  // Returns the wake time step (s): azimuth step / fastest rotor speed.
  double time_step_s() const { return time_step_s_; }
  // Returns the total number of rotors.
  int rotor_count() const { return static_cast<int>(rotors_.size()); }
  // Returns the number of filaments (blades x trailers per blade, all rotors).
  int filament_count() const { return static_cast<int>(filaments_.size()); }
  // Returns the number of segments per filament when the wake is fully grown.
  int segments_per_filament() const { return segments_per_filament_; }
  // Returns the number of wake segments (without images) when fully grown.
  int max_segments() const { return filament_count() * segments_per_filament_; }
  // Returns the first node index (age in release steps) kept at every second
  // / every fourth release step (WakeParams::coarse2_turns / coarse4_turns;
  // larger than any node when off).
  int coarse2_node() const { return coarse2_node_; }
  int coarse4_node() const { return coarse4_node_; }
  // Returns the first node index evaluated only every multirate_steps-th
  // convection step (larger than any node when off).
  int multirate_node() const { return multirate_node_; }
  // Returns the first node index whose segments are old sources at a
  // refresh step (WakeParams::old_source_turns; larger than any node when off).
  int old_source_node() const { return old_source_node_; }
  // One merge of WakeParams::merge2_turns / merge4_turns: filament `source`
  // ends at node `node` and joins filament `target` at node `node - offset`
  // (its youngest marker at the same azimuth). In level order.
  struct FilamentMerge {
    int source = 0;
    int target = 0;
    int node = 0;
    int offset = 0;
  };
  // Returns the merges (empty when off).
  const std::vector<FilamentMerge>& merges() const { return merges_; }
  // Returns the node at which filament f ends (segments_per_filament() + 1
  // if it runs the whole wake length).
  int end_node(int f) const { return end_node_[f]; }

  // One rotor of the model, with derived constants.
  struct Rotor {
    int aircraft = 0;           // Index into aircraft().
    const RotorSpec* spec = nullptr;
    double initial_core_radius_m = 0.0;
  };
  // One filament: a trailer from one blade of one rotor.
  struct Filament {
    int rotor = 0;
    int blade = 0;
    bool root = false;          // Root trailer (opposite sign, released at the cut-out).
  };
  // Returns the rotors.
  const std::vector<Rotor>& rotors() const { return rotors_; }
  // Returns the filaments.
  const std::vector<Filament>& filaments() const { return filaments_; }

 private:
  WakeModel() = default;
  std::vector<AircraftType> aircraft_;
  WakeParams params_;
  std::vector<Rotor> rotors_;
  std::vector<Filament> filaments_;
  int segments_per_filament_ = 0;
  int coarse2_node_ = 0;
  int coarse4_node_ = 0;
  int multirate_node_ = 0;
  int old_source_node_ = 0;
  std::vector<FilamentMerge> merges_;
  std::vector<int> end_node_;
  double time_step_s_ = 0.0;
};

// The evolving wake: marker positions and per-segment strength state.
// Copyable: a copy is a deep copy (wake and step scratch), a snapshot that
// steps on bit for bit like the original.
class WakeState {
 public:
  // An empty state of no filaments; WakeModel::NewState sizes one for a model.
  WakeState();
  WakeState(const WakeState& other);
  WakeState& operator=(const WakeState& other);
  ~WakeState();

  // Returns the simulated time (s) since the state was created.
  double time_s() const;
  // Returns the number of release (azimuth) steps taken: one segment per
  // filament each, however many convection steps covered them.
  long long steps() const;
  // Returns the number of live segments per filament (grows to the maximum).
  int live_segments_per_filament() const;
  // Returns the current number of wake segments (without images).
  int segment_count() const;
  // Returns node k (0 = at the blade, k = live = oldest) of filament f (m).
  Eigen::Vector3d Node(int f, int k) const;
  // Returns the age (s) of node k of filament f.
  double NodeAge(int f, int k) const;
  // Returns the current blade azimuth of rotor r (rad).
  double azimuth(int r) const;
  // Returns the current bound circulation of rotor r (m^2/s).
  double bound_circulation(int r) const;
  // Returns the number of node updates that came out non-finite and were
  // rejected since the state was created (the node kept its old position and
  // its segments lost their circulation).
  long long nonfinite_nodes() const;
  // Returns the number of segments cut for over-stretching (max_stretch).
  long long cut_segments() const;
  // Returns the environment of the last step.
  const WakeEnvironment& environment() const;
  // Multirate old sources (WakeParams::old_source_turns): the refresh steps
  // taken, and the achieved relative error measured at the last refresh
  // (the old sources' velocity used against the refreshed one, L2 over the
  // markers relative to their total velocity; 0 before the second refresh).
  long long old_source_refreshes() const;
  double old_source_achieved_error() const;

 private:
  friend class WakeModel;  // NewState sizes the data.
  friend void StepWake(const WakeModel& model, const WakeInputs& inputs, WakeState& state,
                       InducedVelocityEvaluator& evaluator, double dt,
                       const ParallelFor& parallel_for);
  friend void BuildWakeSegments(const WakeModel& model, const WakeState& state,
                                SegmentSet* segments);
  friend void WakeSegmentProperties(const WakeModel& model, const WakeState& state, int f, int k,
                                    double* gamma, double* core_radius);

  std::unique_ptr<internal::WakeData> data_;  // Never null.
};

// Advances the wake by dt (s) in whole wake steps of model.time_step_s()
// (the remainder is carried to the next call), so the wake resolution does
// not depend on the caller's frame rate. With release_steps_per_convection_step
// K > 1 the n whole steps of a call are convected in ceil(n / K) Heun steps
// (one per call when n <= K), still releasing one segment per wake step.
// Inputs are held constant over dt, except that each aircraft moves with
// its velocity within the interval.
// parallel_for runs the frame step's own loops over the filaments (the
// stage geometries and their segment sets) in chunks of one filament each;
// the evaluator runs its own. The same bits for any ParallelFor.
// REQUIRES: inputs sized for the model, dt >= 0.
void StepWake(const WakeModel& model, const WakeInputs& inputs, WakeState& state,
              InducedVelocityEvaluator& evaluator, double dt,
              const ParallelFor& parallel_for = SerialFor);

// Fills *segments with every live wake segment and, if the model has a ground
// plane, its mirror image (reversed sense). Reuses the set's capacity.
void BuildWakeSegments(const WakeModel& model, const WakeState& state, SegmentSet* segments);

// Returns the circulation (m^2/s, signed along node k -> k+1) and the core
// radius (m) of segment k (between nodes k and k+1) of filament f, including
// fade-out and wall-jet decay. REQUIRES: k < live_segments_per_filament().
void WakeSegmentProperties(const WakeModel& model, const WakeState& state, int f, int k,
                           double* gamma, double* core_radius);

// Returns the number of wake turns needed for the wake to spread along the
// ground to reach_m (m) from the rotor axis, for a rotor of radius R at hub
// height h above the plane with induced velocity scale v_h (m/s): an estimate
// from the wall-jet convection speed, used to size WakeParams::turns.
double TurnsToReach(const RotorSpec& rotor, const WakeParams& params, double hub_height_m,
                    double v_h_m_s, double reach_m);

// The total air velocity (freestream + rotorwash) of a wake state, as a
// FlowField. It caches the segment set; call Refresh() after every step.
class WakeFlowField final : public FlowField {
 public:
  // Keeps references to model, state and evaluator, which must outlive it.
  WakeFlowField(const WakeModel& model, const WakeState& state,
                InducedVelocityEvaluator& evaluator);
  // Rebuilds the cached segments from the state.
  void Refresh();
  void Velocity(const Eigen::Ref<const Eigen::Matrix3Xd>& points,
                Eigen::Ref<Eigen::Matrix3Xd> velocities) override;
  // Returns the cached source segments (wake + images).
  const SegmentSet& segments() const { return segments_; }

 private:
  const WakeModel& model_;
  const WakeState& state_;
  InducedVelocityEvaluator& evaluator_;
  SegmentSet segments_;
};

// Returns the hover induced velocity v_h = sqrt(T / (2 rho pi R^2)) (m/s).
double HoverInducedVelocity(double thrust_n, double radius_m, double rho_kg_m3);

// Returns the bound circulation Gamma = 2 T / (rho Nb Omega R^2) (m^2/s).
double BoundCirculation(double thrust_n, double rho_kg_m3, int blade_count,
                        double omega_rad_s, double radius_m);

}  // namespace rw::core

#endif  // RW_CORE_WAKE_H_
