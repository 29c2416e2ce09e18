// Slice evaluation of the hazard grid (rw/core/hazard.h,
// EvaluateHazardGridCells): the cells of a range from their stations' flow,
// then the grid summary over every cell.
#include <cassert>
#include <cmath>
#include <cstdio>
#include <string>

#include "hazard_cell.h"
#include "rw/core/hazard.h"

namespace rw::core {

Status EvaluateHazardGridCells(const HazardGridModel& model, int first_cell, int count,
                               const Eigen::Ref<const Eigen::Matrix3Xd>& velocities,
                               double air_density_kg_m3, HazardGridState* state) {
  assert(state != nullptr);
  auto fail = [](const std::string& message) { return Status::Error("hazard grid: " + message); };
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
  for (int i = 0; i < count; ++i) {
    internal::EvaluateHazardCell(velocities, static_cast<Eigen::Index>(k_count) * i, k_count, weight,
                                 air_density_kg_m3, thresholds, first_cell + i, state);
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
  return Status::Ok();
}

}  // namespace rw::core
