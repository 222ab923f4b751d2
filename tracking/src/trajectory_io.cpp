// The trajectory CSV: one header line of names and units, one row a frame; lost frames keep
// their row (status "lost") with nan positions, suspect ones their detector's numbers, filled
// ones the interpolation's (docs/tracking.md, "Status and uncertainty").
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "wavetank/tracking/tracker.hpp"

namespace wavetank::tracking {

void write_trajectory_csv(const std::filesystem::path& file, const TrackResult& r) {
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  std::ofstream o(file);
  if (!o) throw std::runtime_error("cannot open '" + file.string() + "' for writing");
  o.precision(10);
  const bool metres = r.scale_source != "none";
  o << "t [s],x_px [px],z_px [px],x [m],z [m],surge [m],heave [m],";
  if (r.has_pitch) o << "pitch [rad],";
  o << "quality [-],residual [px],uncertainty " << (metres ? "[m]" : "[px]") << ",status,method\n";
  auto num = [&](double v) -> std::ofstream& {
    if (std::isfinite(v))
      o << v;
    else
      o << "nan";
    return o;
  };
  for (const auto& s : r.samples) {
    num(s.t) << ',';
    num(s.x_px) << ',';
    num(s.z_px) << ',';
    num(s.x) << ',';
    num(s.z) << ',';
    num(s.surge) << ',';
    num(s.heave) << ',';
    if (r.has_pitch) num(s.pitch) << ',';
    num(s.quality) << ',';
    num(s.residual) << ',';
    num(s.uncertainty) << ',' << s.status << ',' << s.method << '\n';
  }
  if (!o) throw std::runtime_error("error writing '" + file.string() + "'");
}

}  // namespace wavetank::tracking
