// rotorwash-sim: the offline simulator. Runs the free-vortex wake of one
// hovering aircraft and the objects of a YAML file without DDS (the same
// physics the daemon runs) and writes the object poses and cable nodes of
// every solver frame as CSV.
//
// Usage:
//   rotorwash-sim --aircraft TYPE [--weight-n W] --hub X,Y,Z [--deck-height H]
//                 [--wind X,Y,Z] --objects OBJECTS.yaml --duration S --out DIR
//                 [--warmup S] [--physics PHYSICS.yaml] [--hazard HAZARD.yaml]
//                 [--azimuth-step-deg DEG] [--root-trailer 0|1] [--frame-step K]
//   --aircraft    aircraft type of the catalog (rw::server::DefaultAircraftDir())
//   --weight-n    gross weight (N); default: the type's default gross weight
//   --hub         aircraft reference point (rotor hub, m, site frame)
//   --deck-height height of the landing surface above the datum (m); default 0
//   --wind        wind (m/s, site frame); default 0,0,0
//   --objects     object YAML (rw/server/object_config.h);
//                 cables with `attached_to: aircraft` hang from the hook
//   --duration    simulated time (s) > 0
//   --out         output directory (created if missing): poses.csv, cables.csv
//   --warmup      wake time (s) simulated before the objects are released, so
//                 that they meet a developed wake; default: the time the wake
//                 takes to grow to its full length (turns x rotor period)
//   --physics     physics config (rw/server/physics_config.h: ODE solver,
//                 sub-steps, landing surface); default
//                 rw::server::DefaultPhysicsConfigPath() if that file exists,
//                 else the built-in defaults. --deck-height overrides its
//                 ground.deck_height_m; its air density is used for the wake too
//   --hazard      hazard config (rw/server/hazard_config.h); when given, the
//                 hazard grid is evaluated every frame and DIR/hazard.csv is
//                 written: `ix,iy,x,y,mean_force_n,max_force_n,max_index`, one
//                 row per cell (ICD order), statistics over the run's frames
//   --azimuth-step-deg wake release step (deg, (0, 90]); default 18 (WakeParams)
//   --root-trailer 1: release root vortices too (WakeParams::root_trailer);
//                 default 0. The Figure 14 cable buffeting needs them
//   --frame-step  release steps per convection step (1..64,
//                 WakeParams::release_steps_per_convection_step); default 1
//                 (fine step); 5 = one convection step per UH-60A frame, as
//                 a real-time server would run it
// Output: DIR/poses.csv `frame,sim_time,object_id,x,y,z,qw,qx,qy,qz,vx,vy,vz,at_rest`
// (one row per object per frame; frame 0 is the initial state) and
// DIR/cables.csv `frame,sim_time,object_id,node,x,y,z` (nodes from the hook to
// the free end), and with --hazard DIR/hazard.csv. Progress and physics events on stderr. Exit codes: 0 done,
// 1 runtime failure (cannot write the output), 2 bad input.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <numbers>
#include <set>
#include <optional>
#include <string>
#include <vector>

#include "rw/core/aircraft_type.h"
#include "rw/core/induced_velocity.h"
#include "rw/core/multipole.h"
#include "rw/core/wake.h"
#include "rw/physics/world.h"
#include "rw/core/hazard.h"
#include "rw/server/aircraft_catalog.h"
#include "rw/server/hazard_config.h"
#include "rw/server/object_config.h"
#include "rw/server/physics_config.h"

namespace {

constexpr int kExitRuntime = 1;
constexpr int kExitBadInput = 2;
// The id that `attached_to` names for the simulated aircraft.
constexpr const char* kAircraftId = "aircraft";

const char* kUsage =
    "usage: rotorwash-sim --aircraft TYPE [--weight-n W] --hub X,Y,Z [--deck-height H]\n"
    "                     [--wind X,Y,Z] --objects OBJECTS.yaml --duration S --out DIR\n"
    "                     [--warmup S] [--physics PHYSICS.yaml] [--hazard HAZARD.yaml]\n"
    "                     [--azimuth-step-deg DEG] [--root-trailer 0|1] [--frame-step K]\n";

int BadInput(const std::string& message) {
  std::fprintf(stderr, "rotorwash-sim: %s\n%s", message.c_str(), kUsage);
  return kExitBadInput;
}

bool ParseNumber(const std::string& text, double* out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  *out = std::strtod(text.c_str(), &end);
  return errno == 0 && end == text.c_str() + text.size() && std::isfinite(*out);
}

bool ParseVector(const std::string& text, Eigen::Vector3d* out) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    parts.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (parts.size() != 3) return false;
  for (int i = 0; i < 3; ++i) {
    if (!ParseNumber(parts[i], &(*out)[i])) return false;
  }
  return true;
}

struct Options {
  std::string aircraft;
  double weight_n = -1.0;  // < 0: the type's default.
  Eigen::Vector3d hub{0, 0, 0};
  double deck_height_m = 0.0;
  bool has_deck_height = false;  // false: the physics config's ground.deck_height_m.
  Eigen::Vector3d wind{0, 0, 0};
  std::string objects;
  double duration_s = 0.0;
  std::string out;
  double warmup_s = -1.0;  // < 0: the wake's growth time.
  std::string physics;     // Empty: the default physics config if it exists.
  std::string hazard;      // Empty: no hazard grid.
  double azimuth_step_deg = 18.0;
  bool root_trailer = false;
  int frame_step = 1;
};

// Parses argv; returns 0 on success, an exit code otherwise.
int ParseArgs(int argc, char** argv, Options* o) {
  bool has_hub = false, has_duration = false;
  std::set<std::string> seen;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--help" || flag == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    }
    if (i + 1 >= argc) return BadInput("option " + flag + " needs a value");
    const std::string value = argv[++i];
    // As rotorwash-flow: a flag given twice or with an empty value is a
    // mistake, never "the last one wins" or "the default".
    if (!seen.insert(flag).second) return BadInput("option " + flag + " given twice");
    if (value.empty()) return BadInput("option " + flag + " needs a non-empty value");
    if (flag == "--aircraft") {
      o->aircraft = value;
    } else if (flag == "--weight-n") {
      if (!ParseNumber(value, &o->weight_n) || o->weight_n <= 0.0) {
        return BadInput("--weight-n must be a number > 0 (N), got '" + value + "'");
      }
    } else if (flag == "--hub") {
      if (!ParseVector(value, &o->hub)) return BadInput("--hub must be X,Y,Z (m), got '" + value + "'");
      has_hub = true;
    } else if (flag == "--deck-height") {
      if (!ParseNumber(value, &o->deck_height_m)) {
        return BadInput("--deck-height must be a number (m), got '" + value + "'");
      }
      o->has_deck_height = true;
    } else if (flag == "--wind") {
      if (!ParseVector(value, &o->wind)) return BadInput("--wind must be X,Y,Z (m/s), got '" + value + "'");
    } else if (flag == "--objects") {
      o->objects = value;
    } else if (flag == "--duration") {
      if (!ParseNumber(value, &o->duration_s) || o->duration_s <= 0.0) {
        return BadInput("--duration must be a number > 0 (s), got '" + value + "'");
      }
      has_duration = true;
    } else if (flag == "--out") {
      o->out = value;
    } else if (flag == "--warmup") {
      if (!ParseNumber(value, &o->warmup_s) || o->warmup_s < 0.0) {
        return BadInput("--warmup must be a number >= 0 (s), got '" + value + "'");
      }
    } else if (flag == "--azimuth-step-deg") {
      // The range of rotorwash-flow's flag of the same name.
      if (!ParseNumber(value, &o->azimuth_step_deg) || !(o->azimuth_step_deg > 0.0) ||
          o->azimuth_step_deg > 90.0) {
        return BadInput("--azimuth-step-deg must be a number in (0, 90] (deg), got '" + value + "'");
      }
    } else if (flag == "--root-trailer") {
      if (value != "0" && value != "1") {
        return BadInput("--root-trailer must be 0 or 1, got '" + value + "'");
      }
      o->root_trailer = value == "1";
    } else if (flag == "--frame-step") {
      double k = 0.0;
      if (!ParseNumber(value, &k) || k != std::floor(k) || k < 1.0 || k > 64.0) {
        return BadInput("--frame-step must be an integer in 1..64, got '" + value + "'");
      }
      o->frame_step = static_cast<int>(k);
    } else if (flag == "--physics") {
      o->physics = value;
    } else if (flag == "--hazard") {
      o->hazard = value;
    } else {
      return BadInput("unknown option '" + flag + "'");
    }
  }
  if (o->aircraft.empty()) return BadInput("--aircraft is required");
  if (!has_hub) return BadInput("--hub is required");
  if (o->objects.empty()) return BadInput("--objects is required");
  if (!has_duration) return BadInput("--duration is required");
  if (o->out.empty()) return BadInput("--out is required");
  return 0;
}

void WritePoses(std::FILE* f, long long frame, double t, const rw::physics::World& world,
                const std::vector<rw::physics::ObjectHandle>& handles) {
  rw::physics::ObjectPose p;
  for (rw::physics::ObjectHandle h : handles) {
    if (!world.Pose(h, &p)) continue;  // Removed by the guard.
    std::fprintf(f, "%lld,%.6f,%s,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%d\n", frame,
                 t, world.Spec(h)->object_id.c_str(), p.position.x(), p.position.y(),
                 p.position.z(), p.orientation.w(), p.orientation.x(), p.orientation.y(),
                 p.orientation.z(), p.velocity.x(), p.velocity.y(), p.velocity.z(),
                 p.at_rest ? 1 : 0);
  }
}

void WriteCables(std::FILE* f, long long frame, double t, const rw::physics::World& world,
                 const std::vector<rw::physics::ObjectHandle>& handles, Eigen::Matrix3Xd* nodes) {
  for (rw::physics::ObjectHandle h : handles) {
    if (!world.CableNodes(h, nodes)) continue;
    for (Eigen::Index k = 0; k < nodes->cols(); ++k) {
      std::fprintf(f, "%lld,%.6f,%s,%ld,%.9g,%.9g,%.9g\n", frame, t,
                   world.Spec(h)->object_id.c_str(), static_cast<long>(k), (*nodes)(0, k),
                   (*nodes)(1, k), (*nodes)(2, k));
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  if (const int rc = ParseArgs(argc, argv, &opt); rc != 0) return rc;

  std::string error;
  rw::physics::WorldParams world_params;
  std::string physics_path = opt.physics;
  if (physics_path.empty()) {
    std::error_code exists_ec;
    const std::string def = rw::server::DefaultPhysicsConfigPath();
    if (std::filesystem::is_regular_file(def, exists_ec)) physics_path = def;
  }
  if (!physics_path.empty() &&
      !rw::server::LoadPhysicsConfig(physics_path, &world_params, &error)) {
    return BadInput(error);
  }
  if (opt.has_deck_height) {
    world_params.ground.deck_height_m = opt.deck_height_m;
  } else {
    opt.deck_height_m = world_params.ground.deck_height_m;
  }
  if (opt.hub.z() <= opt.deck_height_m) {
    return BadInput("--hub must be above the deck (hub z > deck height " +
                    std::to_string(opt.deck_height_m) + " m)");
  }
  std::fprintf(stderr, "rotorwash-sim: physics config %s\n",
               physics_path.empty() ? "(built-in defaults)" : physics_path.c_str());
  if (world_params.ground.finite_deck) {
    // The wake's images mirror it in an infinite plane at deck height.
    std::fprintf(stderr,
                 "rotorwash-sim: WARNING finite deck: the objects can fall off its edges, but the "
                 "wake is reflected in an infinite plane at the deck's height\n");
  }
  rw::server::HazardConfig hazard_config;
  if (!opt.hazard.empty() && !rw::server::LoadHazardConfig(opt.hazard, &hazard_config, &error)) {
    return BadInput(error);
  }
  rw::core::AircraftType type;
  if (!rw::server::LoadAircraftType(rw::server::DefaultAircraftDir(), opt.aircraft, &type,
                                    &error)) {
    return BadInput(error);
  }
  std::vector<rw::physics::ObjectSpec> specs;
  if (!rw::server::LoadObjectConfig(opt.objects, &specs, &error)) return BadInput(error);
  for (const rw::physics::ObjectSpec& s : specs) {
    if (!s.attached_to.empty() && s.attached_to != kAircraftId) {
      return BadInput(opt.objects + ": object '" + s.object_id + "': field 'attached_to' must be '" +
                      kAircraftId + "' (the simulated aircraft), got '" + s.attached_to + "'");
    }
  }
  const double weight_n = opt.weight_n > 0.0 ? opt.weight_n : type.default_gross_weight_n;

  // Wake: enough turns for the wall jet to reach the farthest object.
  double reach_m = 0.0;
  for (const rw::physics::ObjectSpec& s : specs) {
    reach_m = std::max(reach_m, (s.initial_position - opt.hub).head<2>().norm());
  }
  rw::core::WakeParams wake_params;
  wake_params.azimuth_step_rad = opt.azimuth_step_deg * std::numbers::pi / 180.0;
  wake_params.root_trailer = opt.root_trailer;
  wake_params.release_steps_per_convection_step = opt.frame_step;
  const double rho = world_params.air_density_kg_m3;
  const double hub_height = opt.hub.z() - opt.deck_height_m;
  for (const rw::core::RotorSpec& r : type.rotors) {
    const double v_h = rw::core::HoverInducedVelocity(weight_n * r.thrust_share, r.radius_m, rho);
    const double turns =
        rw::core::TurnsToReach(r, wake_params, hub_height, v_h, reach_m + 0.5 * r.radius_m);
    wake_params.turns = std::max(wake_params.turns, std::min(turns, 40.0));
  }
  std::unique_ptr<rw::core::WakeModel> wake =
      rw::core::WakeModel::Create({type}, wake_params, &error);
  if (wake == nullptr) return BadInput("aircraft '" + opt.aircraft + "': " + error);
  std::unique_ptr<rw::core::WakeState> wake_state = wake->NewState();
  rw::core::MultipoleEvaluator evaluator;
  rw::core::WakeFlowField flow(*wake, *wake_state, evaluator);
  rw::core::WakeInputs inputs = wake->DefaultInputs();
  inputs.aircraft[0].position = opt.hub;
  for (int r = 0; r < wake->rotor_count(); ++r) {
    inputs.thrust_n[r] = weight_n * wake->rotors()[r].spec->thrust_share;
  }
  inputs.environment.wind = opt.wind;
  inputs.environment.deck_height_m = opt.deck_height_m;
  inputs.environment.air_density_kg_m3 = rho;

  // Objects.
  std::unique_ptr<rw::physics::World> world = rw::physics::World::Create(world_params, &error);
  if (world == nullptr) return BadInput(error);
  const Eigen::Vector3d hook =
      rw::physics::HookPosition(type, opt.hub, inputs.aircraft[0].orientation);
  world->SetHook(kAircraftId, hook, Eigen::Vector3d::Zero());
  std::vector<rw::physics::ObjectHandle> handles;
  for (const rw::physics::ObjectSpec& s : specs) {
    rw::physics::ObjectHandle h = world->AddObject(s, &error);
    if (!h.valid()) return BadInput(opt.objects + ": " + error);
    handles.push_back(h);
  }

  // Hazard grid (optional): the flow at its stations every frame, one
  // prepared multipole batch, summarised per cell over the run.
  std::optional<rw::core::HazardGridModel> hazard_grid;
  std::optional<rw::core::HazardGridState> hazard_state;
  rw::core::MultipoleEvaluator hazard_evaluator;
  Eigen::Matrix3Xd hazard_velocity;
  std::vector<double> hazard_sum, hazard_max;
  std::vector<int> hazard_max_index;
  if (!opt.hazard.empty()) {
    rw::core::HazardGridSpec spec = hazard_config.grid;
    spec.deck_height_m = opt.deck_height_m;
    hazard_grid = rw::core::HazardGridModel::Create(spec, hazard_config.person,
                                                     hazard_config.thresholds, &error);
    if (!hazard_grid) return BadInput(opt.hazard + ": " + error);
    hazard_state.emplace(*hazard_grid);
    hazard_evaluator.PrepareTargets(hazard_grid->field_points());
    hazard_velocity.resize(3, hazard_grid->point_count());
    hazard_sum.assign(hazard_grid->cell_count(), 0.0);
    hazard_max.assign(hazard_grid->cell_count(), 0.0);
    hazard_max_index.assign(hazard_grid->cell_count(), 0);
  }

  std::error_code ec;
  std::filesystem::create_directories(opt.out, ec);
  if (ec) {
    std::fprintf(stderr, "rotorwash-sim: cannot create %s: %s\n", opt.out.c_str(), ec.message().c_str());
    return kExitRuntime;
  }
  const std::string poses_path = (std::filesystem::path(opt.out) / "poses.csv").string();
  const std::string cables_path = (std::filesystem::path(opt.out) / "cables.csv").string();
  std::FILE* poses = std::fopen(poses_path.c_str(), "w");
  std::FILE* cables = std::fopen(cables_path.c_str(), "w");
  if (poses == nullptr || cables == nullptr) {
    std::fprintf(stderr, "rotorwash-sim: cannot write to %s\n", opt.out.c_str());
    return kExitRuntime;
  }
  std::fputs("frame,sim_time,object_id,x,y,z,qw,qx,qy,qz,vx,vy,vz,at_rest\n", poses);
  std::fputs("frame,sim_time,object_id,node,x,y,z\n", cables);

  const double dt = 1.0 / type.BladePassageHz();
  double slowest_omega = 1e300;
  for (const rw::core::RotorSpec& r : type.rotors) slowest_omega = std::min(slowest_omega, r.rotor_speed_rad_s);
  const double warmup_s =
      opt.warmup_s >= 0.0 ? opt.warmup_s : wake_params.turns * 2.0 * std::numbers::pi / slowest_omega;
  std::fprintf(stderr,
               "rotorwash-sim: %s at %.0f N, hub (%.2f, %.2f, %.2f), %d objects, wake %.1f turns "
               "(%.1f deg steps, %d per convection step%s), "
               "frame %.4f s, warm-up %.2f s, duration %.2f s\n",
               type.name.c_str(), weight_n, opt.hub.x(), opt.hub.y(), opt.hub.z(),
               static_cast<int>(specs.size()), wake_params.turns, opt.azimuth_step_deg,
               opt.frame_step, opt.root_trailer ? ", root trailers" : "", dt, warmup_s,
               opt.duration_s);
  const long long warmup_frames = static_cast<long long>(std::ceil(warmup_s / dt - 1e-9));
  for (long long f = 0; f < warmup_frames; ++f) {
    rw::core::StepWake(*wake, inputs, *wake_state, evaluator, dt);
    if (f % 50 == 0) {
      std::fprintf(stderr, "rotorwash-sim: warm-up %.2f / %.2f s\n", (f + 1) * dt, warmup_s);
    }
  }

  Eigen::Matrix3Xd nodes;
  std::vector<rw::physics::PhysicsEvent> events;
  WritePoses(poses, 0, 0.0, *world, handles);
  WriteCables(cables, 0, 0.0, *world, handles, &nodes);
  const long long frames = static_cast<long long>(std::ceil(opt.duration_s / dt - 1e-9));
  for (long long f = 1; f <= frames; ++f) {
    rw::core::StepWake(*wake, inputs, *wake_state, evaluator, dt);
    flow.Refresh();
    world->SetHook(kAircraftId, hook, Eigen::Vector3d::Zero());
    world->Step(flow, dt);
    if (hazard_grid) {
      hazard_evaluator.EvaluatePrepared(flow.segments(), wake->params().core_model,
                                        hazard_velocity);
      hazard_velocity.colwise() += inputs.environment.Freestream();
      if (!rw::core::Evaluate(*hazard_grid, hazard_velocity, rho, &*hazard_state, &error)) {
        std::fprintf(stderr, "rotorwash-sim: hazard grid: %s\n", error.c_str());
        return kExitRuntime;
      }
      for (int c = 0; c < hazard_grid->cell_count(); ++c) {
        const double force = hazard_state->force_n[c];
        hazard_sum[c] += force;
        hazard_max[c] = std::max(hazard_max[c], force);
        hazard_max_index[c] = std::max<int>(hazard_max_index[c], hazard_state->index[c]);
      }
    }
    world->DrainEvents(&events);
    for (const rw::physics::PhysicsEvent& e : events) {
      std::fprintf(stderr, "rotorwash-sim: WARNING object '%s': %s\n", e.object_id.c_str(),
                   e.message.c_str());
    }
    events.clear();
    WritePoses(poses, f, world->time_s(), *world, handles);
    WriteCables(cables, f, world->time_s(), *world, handles, &nodes);
    if (f % 50 == 0 || f == frames) {
      std::fprintf(stderr, "rotorwash-sim: frame %lld / %lld, t = %.2f s\n", f, frames, world->time_s());
    }
  }
  const bool ok = std::fclose(poses) == 0 && std::fclose(cables) == 0;
  if (!ok) {
    std::fprintf(stderr, "rotorwash-sim: error writing %s\n", opt.out.c_str());
    return kExitRuntime;
  }
  std::fprintf(stderr, "rotorwash-sim: wrote %s and %s\n", poses_path.c_str(), cables_path.c_str());
  if (hazard_grid) {
    const std::string hazard_path = (std::filesystem::path(opt.out) / "hazard.csv").string();
    std::FILE* h = std::fopen(hazard_path.c_str(), "w");
    if (h == nullptr) {
      std::fprintf(stderr, "rotorwash-sim: cannot write %s\n", hazard_path.c_str());
      return kExitRuntime;
    }
    std::fputs("ix,iy,x,y,mean_force_n,max_force_n,max_index\n", h);
    for (int iy = 0; iy < hazard_grid->ny(); ++iy) {
      for (int ix = 0; ix < hazard_grid->nx(); ++ix) {
        const int c = hazard_grid->CellIndex(ix, iy);
        const Eigen::Vector3d centre = hazard_grid->CellCentre(ix, iy);
        std::fprintf(h, "%d,%d,%.3f,%.3f,%.4g,%.4g,%d\n", ix, iy, centre.x(), centre.y(),
                     hazard_sum[c] / static_cast<double>(std::max(frames, 1LL)), hazard_max[c],
                     hazard_max_index[c]);
      }
    }
    if (std::fclose(h) != 0) {
      std::fprintf(stderr, "rotorwash-sim: error writing %s\n", hazard_path.c_str());
      return kExitRuntime;
    }
    std::fprintf(stderr, "rotorwash-sim: wrote %s (%d cells)\n", hazard_path.c_str(),
                 hazard_grid->cell_count());
  }
  return 0;
}
