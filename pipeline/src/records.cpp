// Readers of the buoy records (records.hpp).
#include "wavetank/pipeline/records.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "wavetank/analysis/readers.hpp"

namespace wavetank::pipeline {
namespace {

std::string channel_list(const analysis::TimeSeries& ts) {
  std::string s;
  for (const auto& c : ts.channels) s += (s.empty() ? "" : ", ") + c.name;
  return s;
}

const analysis::Channel* find(const analysis::TimeSeries& ts, const std::string& name) {
  for (const auto& c : ts.channels)
    if (c.name == name) return &c;
  return nullptr;
}

analysis::Signal relative(const std::vector<double>& t, const std::vector<double>& v, double v0) {
  analysis::Signal s{t, v};
  for (double& x : s.x) x -= v0;
  return s;
}

std::vector<std::string> split(const std::string& line, char d) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream is(line);
  while (std::getline(is, cell, d)) {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
    out.push_back(cell);
  }
  if (!line.empty() && line.back() == d) out.emplace_back();
  return out;
}

/// "surge [m]" -> "surge".
std::string bare(const std::string& h) {
  const auto p = h.find(" [");
  return p == std::string::npos ? h : h.substr(0, p);
}

}  // namespace

double pitch_from_quaternion(double w, double x, double y, double z) {
  // The z-y-x Tait-Bryan angles of a Hamilton quaternion (e.g. Diebel 2006, "Representing
  // attitude: Euler angles, unit quaternions, and rotation vectors", the (3, 2, 1) sequence):
  // the pitch is asin(2 (w y - x z)); the argument is clamped against rounding past +-1.
  return std::asin(std::clamp(2.0 * (w * y - x * z), -1.0, 1.0));
}

double tilt_from_quaternion(double, double x, double y, double) {
  return std::acos(std::clamp(1.0 - 2.0 * (x * x + y * y), -1.0, 1.0));
}

BodyMotion read_body_motion(const std::filesystem::path& file, int mk) {
  const analysis::TimeSeries ts = analysis::read_series(file.string());
  BodyMotion m;
  const std::string tag = "(mk" + std::to_string(mk) + ")";
  const analysis::Channel* x = find(ts, "x" + tag);
  const analysis::Channel* z = find(ts, "z" + tag);
  if (x && z) {
    m.source = file.string() + " mk " + std::to_string(mk);
  } else {
    x = find(ts, "Center.x");
    z = find(ts, "Center.z");
    if (!x || !z)
      throw std::runtime_error(file.string() + ": no columns x" + tag + ", z" + tag +
                               " (our bodies.csv) or Center.x, Center.z (DualSPHysics "
                               "FloatingInfo); columns: " +
                               channel_list(ts));
    m.source = file.string() + " (FloatingInfo)";
  }
  m.x0 = x->values.front();
  m.z0 = z->values.front();
  m.surge = relative(ts.time, x->values, m.x0);
  m.heave = relative(ts.time, z->values, m.z0);
  const analysis::Channel* q[4] = {find(ts, "qw" + tag), find(ts, "qx" + tag), find(ts, "qy" + tag),
                                   find(ts, "qz" + tag)};
  if (q[0] && q[1] && q[2] && q[3]) {
    m.pitch.t = m.tilt.t = ts.time;
    for (std::size_t i = 0; i < ts.time.size(); ++i) {
      const double w = q[0]->values[i], x = q[1]->values[i], y = q[2]->values[i],
                   z = q[3]->values[i];
      m.pitch.x.push_back(pitch_from_quaternion(w, x, y, z));
      m.tilt.x.push_back(tilt_from_quaternion(w, x, y, z));
    }
  }
  m.notes = ts.notes;
  return m;
}

MooringTension read_mooring_tension(const std::filesystem::path& file) {
  const analysis::TimeSeries ts = analysis::read_series(file.string());
  MooringTension mt;
  mt.source = file.string();
  for (int k = 0; k < 64; ++k) {
    const std::string ours = "line" + std::to_string(k);
    for (const char* end : {"fairlead", "anchor"}) {
      const analysis::Channel* t = find(ts, ours + "_" + end + "_tension");
      if (!t) continue;
      std::string nm = ours;  // built piecewise: GCC 12 -Wrestrict false positive on a + " " + b
      nm += ' ';
      nm += end;
      mt.names.push_back(nm);
      mt.tension.push_back({ts.time, t->values});
      const analysis::Channel* p = find(ts, ours + "_" + end + "_peak");
      mt.peak.push_back(p ? analysis::Signal{ts.time, p->values} : analysis::Signal{});
    }
    for (const char* end : {"Fairlead", "Anchor"}) {
      const analysis::Channel* t = find(ts, std::string(end) + "_L" + std::to_string(k));
      if (!t) continue;
      std::string nm(1, 'L');
      nm += std::to_string(k);
      nm += ' ';
      nm += end;
      mt.names.push_back(nm);
      mt.tension.push_back({ts.time, t->values});
      mt.peak.emplace_back();
    }
  }
  if (mt.names.empty())
    throw std::runtime_error(file.string() +
                             ": no mooring tension columns (lineK_fairlead_tension of "
                             "wavetank, or Fairlead_Li of MoorDynPlus); columns: " +
                             channel_list(ts));
  return mt;
}

BodyMotion read_trajectory(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open the trajectory");
  std::string line;
  unsigned n = 0;
  std::vector<std::string> head;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line[0] != '#') {
      head = split(line, ',');
      break;
    }
  }
  auto col = [&](const std::string& name, bool required) -> long {
    for (std::size_t i = 0; i < head.size(); ++i)
      if (bare(head[i]) == name) return static_cast<long>(i);
    if (required)
      throw std::runtime_error(file.string() + ":" + std::to_string(n) + ": no column '" + name +
                               "' in the header (expected t [s], surge [m], heave [m])");
    return -1;
  };
  const long ct = col("t", true), cs = col("surge", true), ch = col("heave", true);
  const long cst = col("status", false);
  BodyMotion m;
  m.source = file.string();
  std::size_t lost = 0, suspect = 0, filled = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line == "\r") continue;
    const auto f = split(line, ',');
    if (f.size() != head.size())
      throw std::runtime_error(file.string() + ":" + std::to_string(n) + ": " +
                               std::to_string(f.size()) + " fields where the header has " +
                               std::to_string(head.size()));
    // Only measurements count (docs/tracking.md): `ok`, `reacquired` and the `filled` rows a
    // user asked for (counted in a note); `lost` and `suspect` frames are left out.
    if (cst >= 0) {
      const std::string& st = f[static_cast<std::size_t>(cst)];
      if (st == "lost") {
        ++lost;
        continue;
      }
      if (st == "suspect") {
        ++suspect;
        continue;
      }
      if (st == "filled") ++filled;
    }
    double v[3];
    const long cols[3] = {ct, cs, ch};
    for (int i = 0; i < 3; ++i) {
      const std::string& s = f[static_cast<std::size_t>(cols[i])];
      char* end = nullptr;
      errno = 0;
      v[i] = std::strtod(s.c_str(), &end);
      if (s.empty() || *end != '\0' || errno != 0 || !std::isfinite(v[i]))
        throw std::runtime_error(file.string() + ":" + std::to_string(n) + ":" +
                                 std::to_string(cols[i] + 1) + ": '" + s +
                                 "' is not a finite number");
    }
    if (!m.surge.t.empty() && !(v[0] > m.surge.t.back()))
      throw std::runtime_error(file.string() + ":" + std::to_string(n) +
                               ": time does not increase");
    m.surge.t.push_back(v[0]);
    m.surge.x.push_back(v[1]);
    m.heave.t.push_back(v[0]);
    m.heave.x.push_back(v[2]);
  }
  if (m.surge.t.size() < 2) throw std::runtime_error(file.string() + ": fewer than 2 tracked rows");
  if (lost > 0) m.notes.push_back(std::to_string(lost) + " lost frames left out");
  if (suspect > 0)
    m.notes.push_back(std::to_string(suspect) + " suspect frames left out (a check failed)");
  if (filled > 0)
    m.notes.push_back(std::to_string(filled) + " frames filled by interpolation (track --fill)");
  return m;
}

analysis::Signal read_column(const std::filesystem::path& file, const std::string& column) {
  const analysis::TimeSeries ts = analysis::read_series(file.string());
  const analysis::Channel& c = ts.channel(column);
  return {ts.time, c.values};
}

}  // namespace wavetank::pipeline
