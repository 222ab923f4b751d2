// The table of a buoy's SPH records: the first one and each [[wave.moored_buoy.sph_run]] /
// [[wave.free_buoy.sph_run]] (another resolution, another boundary), one row each, and the
// change between the two finest resolutions (the convergence column). Each number is one the
// buoy and reflection sections already define, computed by the same functions. Internal to
// the pipeline library.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "context.hpp"

namespace wavetank::pipeline {

/// One SPH record of a buoy, read.
struct BuoyRecord {
  std::string label;         ///< its row (ends in " (synthetic)" when synthetic)
  std::optional<double> dp;  ///< its particle spacing [m]; empty: not part of the convergence
  BodyMotion motion;         ///< surge, heave [m] and pitch [rad] (empty without orientation)
  std::optional<MooringTension> tension;  ///< the line's, moored buoy [N]
  std::filesystem::path gauges;           ///< its run's gauges.csv; empty: no K_R
};

/// The window of the section's metrics: from a0 to a1 [s], the wave's period [s].
struct BuoyWindow {
  double a0 = 0.0, a1 = 0.0, period = 0.0;
};

/// Adds the table of `recs` (in order: the first record, then the further ones) to the
/// report, and its numbers to js["sph_runs"] and, when two or more records have a dp, the
/// change between the two finest to js["convergence"] (docs/pipeline.md, "summary.json").
void buoy_records_table(Context& ctx, const WaveState& w, bool moored, bool synthetic,
                        const std::vector<BuoyRecord>& recs, const BuoyWindow& win,
                        nlohmann::json& js);

}  // namespace wavetank::pipeline
