// The time-series type and its windowing / resampling helpers.
#include "wavetank/analysis/series.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <string>

namespace wavetank::analysis {

namespace {
std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
std::string names_of(const TimeSeries& ts) {
  std::string out;
  for (const auto& c : ts.channels) {
    if (!out.empty()) out += ", ";
    out += "'" + c.name + "'";
  }
  return out.empty() ? "(none)" : out;
}
}  // namespace

const Channel& TimeSeries::channel(const std::string& name) const {
  for (const auto& c : channels)
    if (c.name == name) return c;
  const std::string ln = lower(name);
  for (const auto& c : channels)
    if (lower(c.name) == ln || lower(c.name + " [" + c.unit + "]") == ln) return c;
  // A reader that left a text column out says so in the notes: repeat it here.
  std::string why;
  for (const auto& n : notes)
    if (n.find("column '" + name + "' holds text") != std::string::npos) why = " (" + n + ")";
  throw std::invalid_argument(source + ": no channel named '" + name + "'" + why +
                              "; available: " + names_of(*this));
}

const Channel& TimeSeries::channel(std::size_t index) const {
  if (index >= channels.size()) {
    throw std::invalid_argument(source + ": channel index " + std::to_string(index) +
                                " out of range (" + std::to_string(channels.size()) +
                                " channels: " + names_of(*this) + ")");
  }
  return channels[index];
}

const Channel& TimeSeries::select(const std::string& spec) const {
  if (!spec.empty() && std::all_of(spec.begin(), spec.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c));
      })) {
    // A name made of digits wins over an index.
    for (const auto& c : channels)
      if (c.name == spec) return c;
    return channel(static_cast<std::size_t>(std::stoul(spec)));
  }
  return channel(spec);
}

void TimeSeries::validate() const {
  if (time.size() < 2) {
    throw std::invalid_argument(source + ": at least 2 samples are needed, found " +
                                std::to_string(time.size()));
  }
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (!std::isfinite(time[i]))
      throw std::invalid_argument(source + ": time sample " + std::to_string(i) + " is not finite");
    if (i > 0 && !(time[i] > time[i - 1])) {
      throw std::invalid_argument(source + ": time not increasing at sample " + std::to_string(i) +
                                  " (t = " + std::to_string(time[i]) + " s after " +
                                  std::to_string(time[i - 1]) + " s)");
    }
  }
  for (const auto& c : channels) {
    if (c.values.size() != time.size()) {
      throw std::invalid_argument(source + ": channel '" + c.name + "' has " +
                                  std::to_string(c.values.size()) + " values for " +
                                  std::to_string(time.size()) + " times");
    }
    for (std::size_t i = 0; i < c.values.size(); ++i)
      if (!std::isfinite(c.values[i]))
        throw std::invalid_argument(source + ": channel '" + c.name + "' sample " +
                                    std::to_string(i) + " is not finite");
  }
}

Signal window(const std::vector<double>& t, const std::vector<double>& x, double t0, double t1) {
  if (!(t0 < t1)) {
    throw std::invalid_argument("window: t0 = " + std::to_string(t0) +
                                " s must be below t1 = " + std::to_string(t1) + " s");
  }
  Signal s;
  for (std::size_t i = 0; i < t.size() && i < x.size(); ++i) {
    if (t[i] >= t0 && t[i] <= t1) {
      s.t.push_back(t[i]);
      s.x.push_back(x[i]);
    }
  }
  if (s.t.size() < 2) {
    throw std::invalid_argument("window [" + std::to_string(t0) + ", " + std::to_string(t1) +
                                "] s holds " + std::to_string(s.t.size()) +
                                " samples; the record spans [" +
                                (t.empty() ? std::string("-") : std::to_string(t.front())) + ", " +
                                (t.empty() ? std::string("-") : std::to_string(t.back())) + "] s");
  }
  return s;
}

double median_dt(const std::vector<double>& t) {
  if (t.size() < 2) throw std::invalid_argument("median_dt: fewer than 2 samples");
  std::vector<double> d(t.size() - 1);
  for (std::size_t i = 1; i < t.size(); ++i) d[i - 1] = t[i] - t[i - 1];
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

bool is_uniform(const std::vector<double>& t, double rel_tol) {
  if (t.size() < 3) return true;
  const double dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  for (std::size_t i = 1; i < t.size(); ++i)
    if (std::abs((t[i] - t[i - 1]) - dt) > rel_tol * dt) return false;
  return true;
}

std::vector<double> interpolate(const std::vector<double>& t, const std::vector<double>& x,
                                const std::vector<double>& tq) {
  std::vector<double> out(tq.size());
  const double eps = 1e-9 * std::max(1.0, std::abs(t.back()));
  std::size_t j = 0;
  for (std::size_t i = 0; i < tq.size(); ++i) {
    const double q = tq[i];
    if (q < t.front() - eps || q > t.back() + eps) {
      throw std::domain_error("interpolate: t = " + std::to_string(q) + " s outside [" +
                              std::to_string(t.front()) + ", " + std::to_string(t.back()) + "] s");
    }
    if (j > 0 && q < t[j]) j = 0;
    while (j + 2 < t.size() && t[j + 1] < q) ++j;
    const double w = std::clamp((q - t[j]) / (t[j + 1] - t[j]), 0.0, 1.0);
    out[i] = x[j] + w * (x[j + 1] - x[j]);
  }
  return out;
}

Signal resample_uniform(const Signal& s, double dt) {
  if (dt <= 0.0) dt = median_dt(s.t);
  const auto n = static_cast<std::size_t>(std::floor((s.t.back() - s.t.front()) / dt + 1e-9)) + 1;
  Signal r;
  r.t.resize(n);
  for (std::size_t i = 0; i < n; ++i) r.t[i] = s.t.front() + static_cast<double>(i) * dt;
  r.x = interpolate(s.t, s.x, r.t);
  return r;
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

double stddev(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

}  // namespace wavetank::analysis
