// Slice evaluation of the hazard grid (rw/core/hazard.h,
// EvaluateHazardGridCells): the cells of a range from their stations' flow,
// then the grid summary over every cell.
#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "rw/core/hazard.h"

namespace rw::core {

bool EvaluateHazardGridCells(const HazardGridModel& model, int first_cell, int count,
                             const Eigen::Ref<const Eigen::Matrix3Xd>& velocities,
                             double air_density_kg_m3, HazardGridState* state,
                             std::string* error) {
  assert(state != nullptr);
  auto fail = [error](std::string message) {
    if (error != nullptr) *error = "hazard grid: " + std::move(message);
    return false;
  };
  const int cells = model.cell_count();
  const int k_count = model.hazard().station_count();
  if (first_cell < 0 || count < 0 || first_cell > cells - count) {
    return fail("cell range [" + std::to_string(first_cell) + ", " +
                std::to_string(first_cell + count) + ") is not within the " +
                std::to_string(cells) + " cells");
  }
  if (velocities.cols() != static_cast<Eigen::Index>(count) * k_count) {
    return fail("got " + std::to_string(velocities.cols()) + " velocities, need " +
                std::to_string(static_cast<long long>(count) * k_count) + " (" +
                std::to_string(k_count) + " per cell)");
  }
  if (!(std::isfinite(air_density_kg_m3) && air_density_kg_m3 > 0.0)) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%g", air_density_kg_m3);
    return fail(std::string("air density must be positive and finite, got ") + buf + " kg/m^3");
  }
  if (static_cast<int>(state->force_n.size()) != cells ||
      static_cast<int>(state->index.size()) != cells) {
    return fail("the state has " + std::to_string(state->force_n.size()) + " cells, the model " +
                std::to_string(cells) + " (state made for another grid)");
  }
  const HazardThresholds& thresholds = model.hazard().thresholds();
  const double* weight = model.hazard().station_weights().data();
  // The same summation as EvaluateHazardGrid, so a slice and a whole-grid
  // refresh of the same flow give the same bits.
  constexpr double kFloatMax = std::numeric_limits<float>::max();
  for (int i = 0; i < count; ++i) {
    const int c = first_cell + i;
    const int j0 = k_count * i;
    double q = 0.0;
    for (int k = 0; k < k_count; ++k) {
      const double ux = velocities(0, j0 + k);
      const double uy = velocities(1, j0 + k);
      q += weight[k] * (ux * ux + uy * uy);
    }
    const double f = air_density_kg_m3 * q;
    if (!(f <= kFloatMax)) {
      state->force_n[c] = std::numeric_limits<float>::quiet_NaN();
      state->index[c] = 3;
    } else {
      state->force_n[c] = static_cast<float>(f);
      state->index[c] = static_cast<std::uint8_t>(HazardIndex(f, thresholds));
    }
  }
  // The summary over the whole grid. The float force is what a station sees;
  // max_force_n is taken from it (the slice's doubles are gone for the other
  // cells), which differs from the whole-grid evaluation's double maximum by
  // the float rounding only.
  state->cells_per_index = {0, 0, 0, 0};
  state->max_force_n = 0.0;
  state->max_force_cell = -1;
  state->nonfinite_cells = 0;
  for (int c = 0; c < cells; ++c) {
    const float f = state->force_n[c];
    if (std::isnan(f)) {
      ++state->nonfinite_cells;
    } else if (static_cast<double>(f) > state->max_force_n) {
      state->max_force_n = static_cast<double>(f);
      state->max_force_cell = c;
    }
    ++state->cells_per_index[state->index[c]];
  }
  return true;
}

}  // namespace rw::core
