// The validation of WakeParams (wake_internal.h): every field's range and
// the combinations that cannot be run together, with a message naming them.
#include <numbers>
#include <string>
#include <utility>

#include "wake_internal.h"

namespace rw::core::internal {

Status ValidateWakeParams(const WakeParams& params) {
  constexpr double kPi = std::numbers::pi;
  auto fail = [](std::string msg) { return Status::Error(std::move(msg)); };
  if (!(params.azimuth_step_rad > 0.0 && params.azimuth_step_rad <= kPi / 4.0))
    return fail("wake model: azimuth_step_rad must be in (0, pi/4]");
  if (!(params.turns >= 0.5 && params.turns <= 400.0))
    return fail("wake model: turns must be in [0.5, 400]");
  if (!(params.fade_turns >= 0.0 && params.fade_turns <= params.turns))
    return fail("wake model: fade_turns must be in [0, turns]");
  if (!(params.initial_core_radius_chords > 0.0) || !(params.min_initial_core_radius_m > 0.0))
    return fail("wake model: initial core radius must be positive");
  if (!(params.kinematic_viscosity_m2_s > 0.0))
    return fail("wake model: kinematic_viscosity_m2_s must be positive");
  if (!(params.wall_jet_decay_exponent >= 0.0 && params.wall_jet_decay_exponent <= 3.0))
    return fail("wake model: wall_jet_decay_exponent must be in [0, 3]");
  if (!(params.ground_layer_height_radii >= 0.0))
    return fail("wake model: ground_layer_height_radii must be >= 0");
  if (!(params.min_height_above_plane_m >= 0.0))
    return fail("wake model: min_height_above_plane_m must be >= 0");
  if (!(params.max_stretch >= 0.0))
    return fail("wake model: max_stretch must be >= 0 (0 disables the cut)");
  if (!(params.stretch_window_rad >= 0.0 && params.stretch_window_rad <= 2.0 * kPi))
    return fail("wake model: stretch_window_rad must be in [0, 2 pi]");
  if (!(params.release_steps_per_convection_step >= 1 &&
        params.release_steps_per_convection_step <= 64))
    return fail("wake model: release_steps_per_convection_step must be in [1, 64]");
  if (!(params.coarse2_turns >= 0.0 && params.coarse2_turns <= 400.0))
    return fail("wake model: coarse2_turns must be in [0, 400] (0: off; beyond turns: inactive)");
  if (!(params.coarse4_turns >= 0.0 && params.coarse4_turns <= 400.0))
    return fail("wake model: coarse4_turns must be in [0, 400] (0: off; beyond turns: inactive)");
  if (params.coarse2_turns > 0.0 && params.coarse4_turns > 0.0 &&
      params.coarse4_turns < params.coarse2_turns)
    return fail("wake model: coarse4_turns must be >= coarse2_turns when both are set");
  if (!(params.merge2_turns >= 0.0 && params.merge2_turns <= 400.0))
    return fail("wake model: merge2_turns must be in [0, 400] (0: off; beyond turns: inactive)");
  if (!(params.merge4_turns >= 0.0 && params.merge4_turns <= 400.0))
    return fail("wake model: merge4_turns must be in [0, 400] (0: off; beyond turns: inactive)");
  if (params.merge2_turns > 0.0 && params.merge4_turns > 0.0 &&
      params.merge4_turns < params.merge2_turns)
    return fail("wake model: merge4_turns must be >= merge2_turns when both are set");
  if ((params.merge2_turns > 0.0 || params.merge4_turns > 0.0) &&
      (params.coarse2_turns > 0.0 || params.coarse4_turns > 0.0))
    return fail("wake model: merge2_turns / merge4_turns cannot be combined with coarse2_turns / coarse4_turns");
  if (!(params.multirate_steps >= 1 && params.multirate_steps <= 16))
    return fail("wake model: multirate_steps must be in [1, 16] (1: off)");
  if (!(params.multirate_turns >= 0.0 && params.multirate_turns <= 400.0))
    return fail("wake model: multirate_turns must be in [0, 400] (beyond turns: inactive)");
  if (!(params.old_source_turns >= 0.0 && params.old_source_turns <= 400.0))
    return fail("wake model: old_source_turns must be in [0, 400] (0: off; beyond turns: inactive)");
  if (!(params.old_source_max_steps >= 1 && params.old_source_max_steps <= 64))
    return fail("wake model: old_source_max_steps must be in [1, 64]");
  if (!(params.old_source_error > 0.0 && params.old_source_error <= 1.0))
    return fail("wake model: old_source_error must be in (0, 1]");
  if (!(params.old_source_local_nodes >= 0 && params.old_source_local_nodes <= 64))
    return fail("wake model: old_source_local_nodes must be in [0, 64]");
  if (params.old_source_turns > 0.0 && params.old_source_local_nodes > 0 &&
      (params.coarse2_turns > 0.0 || params.coarse4_turns > 0.0))
    return fail("wake model: old_source_local_nodes cannot be combined with coarse2_turns / coarse4_turns (use 0)");
  if (params.old_source_turns > 0.0 && params.multirate_steps > 1)
    return fail("wake model: old_source_turns cannot be combined with multirate_steps > 1");

  return Status::Ok();
}

}  // namespace rw::core::internal
