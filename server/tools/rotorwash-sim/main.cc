// rotorwash-sim: the offline simulator. Runs the site pipeline (the one the
// daemon runs) with one hovering aircraft and the objects of a YAML file,
// without DDS, and writes the object poses and cable nodes of every frame as
// CSV. `rotorwash-sim --help` lists the flags; exit codes: 0 done,
// 1 runtime failure (cannot write the output), 2 bad input. With
// --site-config the site is built from a rotorwashd config by the daemon's
// own BuildSiteConfig, so the same objects and hover give the daemon's
// poses bit for bit (tests/integration/sim_daemon_agree_test.py).
//
// Output: DIR/poses.csv `frame,sim_time,object_id,x,y,z,qw,qx,qy,qz,vx,vy,vz,at_rest`
// (one row per object per frame; frame 0 is the initial state, sim_time
// counts from the release of the objects), DIR/cables.csv
// `frame,sim_time,object_id,node,x,y,z` (nodes from the hook to the free end),
// and with --hazard DIR/hazard.csv `ix,iy,x,y,mean_force_n,max_force_n,max_index`,
// one row per cell (ICD order), statistics over the run's frames. Poses and
// cable nodes are written with 17 significant digits (%.17g), so a double
// reads back exactly.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "rw/physics/site.h"
#include "rw/server/aircraft_catalog.h"
#include "rw/server/cli_flags.h"
#include "rw/server/daemon_config.h"
#include "rw/server/hazard_config.h"
#include "rw/server/object_config.h"
#include "rw/server/physics_config.h"
#include "rw/server/thread_pool.h"

namespace {

using rw::server::FlagSpec;
using rw::server::FormatNumber;

constexpr int kExitRuntime = 1;
constexpr int kExitBadInput = 2;
// The flags that --site-config replaces (the site config decides them).
constexpr const char* kSiteConfigExcludes[] = {
    "--deck-height", "--physics", "--hazard", "--azimuth-step-deg", "--root-trailer",
    "--release-steps-per-convection-step", "--catalog"};

struct Options {
  bool help = false;
  std::string aircraft;
  double weight_n = 0.0;  // 0: the type's default.
  Eigen::Vector3d hub{0, 0, 0};
  double deck_height_m = 0.0;
  Eigen::Vector3d wind{0, 0, 0};
  std::string objects;
  double duration_s = 0.0;
  std::string out;
  double warmup_s = -1.0;  // < 0: the wake's growth time.
  std::string physics;     // Empty: the default physics config if it exists.
  std::string hazard;      // Empty: no hazard grid.
  double azimuth_step_deg = 18.0;
  int root_trailer = 0;
  int release_steps_per_convection_step = 0;
  int threads = 1;
  std::string catalog_dir;
  std::string site_config;            // Empty: the site from the flags.
  std::string aircraft_id = "aircraft";  // The id `attached_to` names.
};

std::vector<FlagSpec> Flags(Options* o) {
  const double inf = std::numeric_limits<double>::infinity();
  return {
      {"--help", "", "print this help", &o->help},
      {"--aircraft", "TYPE", "aircraft type of the catalog (e.g. UH-60A)", &o->aircraft, "", -inf,
       inf, false, true},
      {"--weight-n", "W", "gross weight", &o->weight_n, "N", 0.0, inf, true, false,
       "the type's default gross weight"},
      {"--hub", "X,Y,Z", "aircraft reference point (rotor hub, m, site frame)", &o->hub, "", -inf,
       inf, false, true},
      {"--deck-height", "H", "height of the landing surface above the datum; overrides the\nphysics config's ground.deck_height_m",
       &o->deck_height_m, "m", -inf, inf, false, false, "the physics config's"},
      {"--wind", "X,Y,Z", "wind (m/s, site frame)", &o->wind},
      {"--objects", "FILE", "object YAML (rw/server/object_config.h); cables with\n`attached_to: aircraft` hang from the hook",
       &o->objects, "", -inf, inf, false, true},
      {"--duration", "S", "simulated time after the objects are released", &o->duration_s, "s",
       0.0, inf, true, true},
      {"--out", "DIR", "output directory (created if missing)", &o->out, "", -inf, inf, false,
       true},
      {"--warmup", "S", "wake time simulated before the objects are released, so that\nthey meet a developed wake",
       &o->warmup_s, "s", 0.0, inf, false, false,
       "the time the wake takes to grow to its length (turns x rotor period)"},
      {"--physics", "FILE", "physics config (rw/server/physics_config.h)", &o->physics, "", -inf,
       inf, false, false, "$RW_CONFIG_DIR/physics.yaml or the source tree's, if it exists"},
      {"--hazard", "FILE", "hazard config (rw/server/hazard_config.h); when given, the grid\nis evaluated every frame and DIR/hazard.csv is written",
       &o->hazard, "", -inf, inf, false, false, "no grid"},
      {"--azimuth-step-deg", "D", "wake release step", &o->azimuth_step_deg, "deg", 0.0, 90.0,
       true},
      {"--root-trailer", "0|1", "1: release root vortices too (the Figure 14 buffeting needs them)",
       &o->root_trailer, "", 0.0, 1.0},
      {"--release-steps-per-convection-step", "K",
       "azimuth (release) steps one convection step covers; 0: one\nconvection step per frame, as the daemon runs",
       &o->release_steps_per_convection_step, "", 0.0, 64.0},
      {"--threads", "N", "threads", &o->threads, "", 1.0,
       static_cast<double>(rw::server::ThreadPool::kMaxThreads)},
      {"--catalog", "DIR", "aircraft catalog directory", &o->catalog_dir, "", -inf, inf, false,
       false, "$RW_CONFIG_DIR/aircraft, else the source tree's, else /etc/rotorwashd/aircraft"},
      {"--site-config", "FILE",
       "a rotorwashd config (config/rotorwashd.yaml keys): the site is built\n"
       "from it as rotorwashd builds it (catalog, physics and hazard files, grid,\n"
       "served region, field accuracy, frame step and rate, limits); excludes\n"
       "--deck-height, --physics, --hazard, --catalog, --azimuth-step-deg,\n"
       "--root-trailer, --release-steps-per-convection-step",
       &o->site_config, "", -inf, inf, false, false, "the site from the other flags"},
      {"--aircraft-id", "ID", "aircraft_id of the simulated aircraft (what `attached_to` names)",
       &o->aircraft_id, "", -inf, inf, false, false, "aircraft"},
  };
}

std::string Usage() {
  Options defaults;
  return "usage: rotorwash-sim --aircraft TYPE --hub X,Y,Z --objects OBJECTS.yaml --duration S\n"
         "                     --out DIR [options]\n"
         "\n"
         "Runs the site pipeline (the daemon's) with one hovering aircraft and the objects of\n"
         "a YAML file and writes DIR/poses.csv and DIR/cables.csv (and DIR/hazard.csv with\n"
         "--hazard or a site config with a grid). SI units, site frame (z up). With\n"
         "--site-config FILE the site is rotorwashd's for that config: the same hover and\n"
         "objects (--warmup 0, objects present before the daemon's first frame) give the\n"
         "daemon's driven-clock poses bit for bit.\n"
         "\n" +
         rw::server::FlagsUsage(Flags(&defaults)) +
         "\nExit codes: 0 done, 1 runtime failure, 2 bad input.\n";
}

int BadInput(const std::string& message) {
  std::fprintf(stderr, "rotorwash-sim: error: %s\n", message.c_str());
  return kExitBadInput;
}

void WritePoses(std::FILE* f, long long frame, double t, const rw::physics::FrameOutputs& out) {
  for (const rw::physics::ObjectOutput& o : out.objects) {
    const rw::physics::ObjectPose& p = o.pose;
    std::fprintf(f, "%lld,%.17g,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d\n",
                 frame, t,
                 o.object_id.c_str(), p.position.x(), p.position.y(), p.position.z(),
                 p.orientation.w(), p.orientation.x(), p.orientation.y(), p.orientation.z(),
                 p.velocity.x(), p.velocity.y(), p.velocity.z(), p.at_rest ? 1 : 0);
  }
}

void WriteCables(std::FILE* f, long long frame, double t, const rw::physics::FrameOutputs& out) {
  for (const rw::physics::ObjectOutput& o : out.objects) {
    for (Eigen::Index k = 0; k < o.cable_nodes.cols(); ++k) {
      std::fprintf(f, "%lld,%.17g,%s,%ld,%.17g,%.17g,%.17g\n", frame, t, o.object_id.c_str(),
                   static_cast<long>(k), o.cable_nodes(0, k), o.cable_nodes(1, k),
                   o.cable_nodes(2, k));
    }
  }
}

// The site from the flags: the region served is the objects (and the grid,
// if any). Returns 0, or the exit code after printing the error.
int SiteFromFlags(const Options& opt, const std::vector<std::string>& given,
                  const std::vector<rw::physics::ObjectSpec>& specs, rw::physics::SiteConfig* config) {
  std::string error;
  rw::physics::WorldParams world_params;
  std::string physics_path = opt.physics;
  std::error_code ec;
  if (physics_path.empty() &&
      std::filesystem::is_regular_file(rw::server::DefaultPhysicsConfigPath(), ec)) {
    physics_path = rw::server::DefaultPhysicsConfigPath();
  }
  if (!physics_path.empty() &&
      !rw::server::LoadPhysicsConfig(physics_path, &world_params, &error)) {
    return BadInput(error);
  }
  if (rw::server::FlagGiven(given, "--deck-height")) world_params.ground.deck_height_m = opt.deck_height_m;
  std::fprintf(stderr, "rotorwash-sim: physics config %s\n",
               physics_path.empty() ? "(built-in defaults)" : physics_path.c_str());
  rw::server::HazardConfig hazard_config;
  if (!opt.hazard.empty() && !rw::server::LoadHazardConfig(opt.hazard, &hazard_config, &error)) {
    return BadInput(error);
  }
  const std::string catalog = opt.catalog_dir.empty() ? rw::server::DefaultAircraftDir() : opt.catalog_dir;
  rw::core::AircraftType type;
  if (!rw::server::LoadAircraftType(catalog, opt.aircraft, &type, &error)) return BadInput(error);

  config->aircraft_types = {type};
  config->wake.azimuth_step_rad = opt.azimuth_step_deg * std::numbers::pi / 180.0;
  config->wake.root_trailer = opt.root_trailer == 1;
  config->wake.release_steps_per_convection_step = opt.release_steps_per_convection_step;
  config->world = world_params;
  for (const rw::physics::ObjectSpec& s : specs) {
    const Eigen::Vector3d& at = s.attached_to.empty() ? s.initial_position : opt.hub;
    config->served_region_m.push_back(at.head<2>());
  }
  if (!opt.hazard.empty()) {
    config->hazard.enabled = true;
    config->hazard.grid = hazard_config.grid;
    config->hazard.person = hazard_config.person;
    config->hazard.thresholds = hazard_config.thresholds;
    const rw::core::HazardGridSpec& g = hazard_config.grid;
    for (int cx = -1; cx <= 1; cx += 2) {
      for (int cy = -1; cy <= 1; cy += 2) {
        config->served_region_m.push_back(
            g.centre_m + Eigen::Vector2d(0.5 * cx * g.extent_x_m, 0.5 * cy * g.extent_y_m));
      }
    }
  }
  config->limits.max_objects = std::max<int>(config->limits.max_objects, static_cast<int>(specs.size()));
  return 0;
}

// The site of a rotorwashd config, built by the daemon's BuildSiteConfig
// (the same catalog, files, grid, served region, accuracy, frame step and
// rate, limits). Returns 0, or the exit code after printing the error.
int SiteFromDaemonConfig(const Options& opt, const std::vector<std::string>& given,
                         rw::physics::SiteConfig* config) {
  for (const char* flag : kSiteConfigExcludes) {
    if (rw::server::FlagGiven(given, flag)) {
      return BadInput(std::string(flag) + " cannot be combined with --site-config (the site config decides it)");
    }
  }
  rw::core::Result<rw::server::DaemonConfig> daemon = rw::server::LoadDaemonConfig(opt.site_config);
  if (!daemon.ok()) return BadInput(daemon.message());
  rw::core::Result<rw::physics::SiteConfig> site = rw::server::BuildSiteConfig(*daemon);
  if (!site.ok()) return BadInput(opt.site_config + ": " + site.message());
  *config = std::move(site).value();
  std::fprintf(stderr, "rotorwash-sim: site config %s (the daemon's site)\n", opt.site_config.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  std::vector<std::string> given;
  if (rw::core::Status s = rw::server::ParseFlags(Flags(&opt), {argv + 1, argv + argc}, &given);
      !s.ok()) {
    std::fprintf(stderr, "rotorwash-sim: error: %s\n", s.message().c_str());
    return kExitBadInput;
  }
  if (opt.help) {
    std::fputs(Usage().c_str(), stdout);
    return 0;
  }

  // The site: from a rotorwashd config, or from the flags.
  rw::physics::SiteConfig config;
  const rw::core::AircraftType* type = nullptr;
  std::string error;
  std::vector<rw::physics::ObjectSpec> specs;
  if (!rw::server::LoadObjectConfig(opt.objects, &specs, &error)) return BadInput(error);
  const int site_rc = opt.site_config.empty() ? SiteFromFlags(opt, given, specs, &config)
                                              : SiteFromDaemonConfig(opt, given, &config);
  if (site_rc != 0) return site_rc;
  for (const rw::core::AircraftType& t : config.aircraft_types) {
    if (t.name == opt.aircraft) type = &t;
  }
  if (type == nullptr) return BadInput("unknown aircraft type \"" + opt.aircraft + "\"");
  const rw::physics::WorldParams& world_params = config.world;
  const double deck = world_params.ground.deck_height_m;
  if (opt.hub.z() <= deck) {
    return BadInput("--hub must be above the deck (hub z > deck height " + FormatNumber(deck) + " m)");
  }
  if (world_params.ground.finite_deck) {
    std::fprintf(stderr,
                 "rotorwash-sim: WARNING finite deck: the objects can fall off its edges, but the "
                 "wake is reflected in an infinite plane at the deck's height\n");
  }
  for (const rw::physics::ObjectSpec& s : specs) {
    if (!s.attached_to.empty() && s.attached_to != opt.aircraft_id) {
      return BadInput(opt.objects + ": object '" + s.object_id + "': field 'attached_to' must be '" +
                      opt.aircraft_id + "' (the simulated aircraft, --aircraft-id), got '" +
                      s.attached_to + "'");
    }
  }
  rw::core::Result<std::unique_ptr<rw::physics::SiteModel>> made =
      rw::physics::SiteModel::Create(config);
  if (!made.ok()) return BadInput(made.message());
  const rw::physics::SiteModel& model = **made;
  rw::server::ThreadPool pool(opt.threads);
  std::unique_ptr<rw::physics::SiteState> state = model.NewState(pool.AsParallelFor());

  rw::physics::FrameInputs inputs;
  rw::physics::AircraftInput aircraft;
  aircraft.aircraft_id = opt.aircraft_id;
  aircraft.type_name = type->name;
  aircraft.pose.position = opt.hub;
  aircraft.gross_weight_n = opt.weight_n;
  inputs.aircraft.push_back(aircraft);
  inputs.environment.wind = opt.wind;
  inputs.environment.deck_height_m = deck;
  inputs.environment.air_density_kg_m3 = world_params.air_density_kg_m3;
  if (rw::core::Status st = rw::physics::ValidateAircraftInput(model, aircraft); !st.ok()) {
    return BadInput("aircraft: " + st.message());
  }
  const double turns =
      rw::physics::SiteWakeTurns(config, *type, opt.hub, opt.weight_n, world_params.air_density_kg_m3);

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

  const double dt = rw::physics::SiteFramePeriod(model, *state, &inputs);
  double slowest_omega = 1e300;
  for (const rw::core::RotorSpec& r : type->rotors) slowest_omega = std::min(slowest_omega, r.rotor_speed_rad_s);
  const double warmup_s = opt.warmup_s >= 0.0 ? opt.warmup_s : turns * 2.0 * std::numbers::pi / slowest_omega;
  std::fprintf(stderr,
               "rotorwash-sim: %s at %.0f N, hub (%.2f, %.2f, %.2f), %d objects, wake %.1f turns "
               "(%.1f deg steps%s), frame %.4f s, warm-up %.2f s, duration %.2f s\n",
               type->name.c_str(), opt.weight_n > 0.0 ? opt.weight_n : type->default_gross_weight_n,
               opt.hub.x(), opt.hub.y(), opt.hub.z(), static_cast<int>(specs.size()), turns,
               opt.azimuth_step_deg, opt.root_trailer ? ", root trailers" : "", dt, warmup_s,
               opt.duration_s);
  rw::physics::FrameOutputs out;
  const long long warmup_frames = static_cast<long long>(std::ceil(warmup_s / dt - 1e-9));
  for (long long f = 0; f < warmup_frames; ++f) {
    rw::physics::Step(model, *state, inputs, dt, &out);
    if (f % 50 == 0) std::fprintf(stderr, "rotorwash-sim: warm-up %.2f / %.2f s\n", (f + 1) * dt, warmup_s);
  }
  // The objects are released into the developed wake. With a site config
  // they enter as the daemon adds the objects that arrived between two
  // frames: in object_id order (the world's slot order, and so the order of
  // the evaluation batch and of the ODE bodies, follows it).
  // (An index order: ObjectSpec holds Eigen members that std::stable_sort's
  // unaligned buffer must not hold.)
  std::vector<size_t> order(specs.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  if (!opt.site_config.empty()) {
    std::stable_sort(order.begin(), order.end(), [&specs](size_t a, size_t b) {
      return specs[a].object_id < specs[b].object_id;
    });
  }
  for (size_t i : order) {
    const rw::physics::ObjectSpec& s = specs[i];
    if (rw::core::Status st = rw::physics::UpsertObject(model, *state, s); !st.ok()) {
      return BadInput(opt.objects + ": " + st.message());
    }
  }
  const rw::core::HazardGridModel* grid = rw::physics::HazardGridModelOf(*state);
  std::vector<double> hazard_sum, hazard_max;
  std::vector<int> hazard_max_index;
  if (grid != nullptr) {
    hazard_sum.assign(grid->cell_count(), 0.0);
    hazard_max.assign(grid->cell_count(), 0.0);
    hazard_max_index.assign(grid->cell_count(), 0);
  }
  const double release_s = rw::physics::SiteTime(*state);
  rw::physics::SiteObjects(*state, &out.objects);  // Frame 0: the initial state.
  WritePoses(poses, 0, 0.0, out);
  WriteCables(cables, 0, 0.0, out);
  const long long frames = static_cast<long long>(std::ceil(opt.duration_s / dt - 1e-9));
  for (long long f = 1; f <= frames; ++f) {
    rw::physics::Step(model, *state, inputs, dt, &out);
    for (const rw::physics::SiteEvent& e : out.events) {
      std::fprintf(stderr, "rotorwash-sim: WARNING %s '%s': %s\n", e.source.c_str(), e.key.c_str(),
                   e.message.c_str());
    }
    // The site's own clock (the sum of the frames' dt, as the daemon's
    // ObjectPose.sim_time), from the release.
    const double t = rw::physics::SiteTime(*state) - release_s;
    if (grid != nullptr) {
      const rw::core::HazardGridState& g = *rw::physics::HazardGrid(*state);
      for (int c = 0; c < grid->cell_count(); ++c) {
        const double force = static_cast<double>(g.force_n[c]);
        hazard_sum[c] += force;
        hazard_max[c] = std::max(hazard_max[c], force);
        hazard_max_index[c] = std::max<int>(hazard_max_index[c], g.index[c]);
      }
    }
    WritePoses(poses, f, t, out);
    WriteCables(cables, f, t, out);
    if (f % 50 == 0 || f == frames) {
      std::fprintf(stderr, "rotorwash-sim: frame %lld / %lld, t = %.2f s\n", f, frames, t);
    }
  }
  const bool ok = std::fclose(poses) == 0 && std::fclose(cables) == 0;
  if (!ok) {
    std::fprintf(stderr, "rotorwash-sim: error writing %s\n", opt.out.c_str());
    return kExitRuntime;
  }
  std::fprintf(stderr, "rotorwash-sim: wrote %s and %s\n", poses_path.c_str(), cables_path.c_str());
  if (grid != nullptr) {
    const std::string hazard_path = (std::filesystem::path(opt.out) / "hazard.csv").string();
    std::FILE* h = std::fopen(hazard_path.c_str(), "w");
    if (h == nullptr) {
      std::fprintf(stderr, "rotorwash-sim: cannot write %s\n", hazard_path.c_str());
      return kExitRuntime;
    }
    std::fputs("ix,iy,x,y,mean_force_n,max_force_n,max_index\n", h);
    for (int iy = 0; iy < grid->ny(); ++iy) {
      for (int ix = 0; ix < grid->nx(); ++ix) {
        const int c = grid->CellIndex(ix, iy);
        const Eigen::Vector3d centre = grid->CellCentre(ix, iy);
        std::fprintf(h, "%d,%d,%.3f,%.3f,%.4g,%.4g,%d\n", ix, iy, centre.x(), centre.y(),
                     hazard_sum[c] / static_cast<double>(std::max(frames, 1LL)), hazard_max[c],
                     hazard_max_index[c]);
      }
    }
    if (std::fclose(h) != 0) {
      std::fprintf(stderr, "rotorwash-sim: error writing %s\n", hazard_path.c_str());
      return kExitRuntime;
    }
    std::fprintf(stderr, "rotorwash-sim: wrote %s (%d cells)\n", hazard_path.c_str(), grid->cell_count());
  }
  return 0;
}
