// wavetank.analysis: readers to TimeSeries (channels as numpy views, no copy), reflection,
// decay, spectra, wave statistics and comparison metrics. The long calls release the GIL.
#include <optional>
#include <stdexcept>

#include "common.hpp"
#include "wavetank/analysis/compare.hpp"
#include "wavetank/analysis/decay.hpp"
#include "wavetank/analysis/readers.hpp"
#include "wavetank/analysis/reflection.hpp"
#include "wavetank/analysis/series.hpp"
#include "wavetank/analysis/spectrum.hpp"
#include "wavetank/analysis/waves.hpp"

namespace wavetank::python {

namespace an = wavetank::analysis;
using namespace pybind11::literals;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
using nogil = py::call_guard<py::gil_scoped_release>;

namespace {

an::Signal signal(const Array& t, const Array& x) {
  an::Signal s{to_vector(t, "t"), to_vector(x, "x")};
  if (s.t.size() != s.x.size())
    throw std::invalid_argument("t and x: " + std::to_string(s.t.size()) + " times for " +
                                std::to_string(s.x.size()) + " values");
  return s;
}

an::DsphKind parse_kind(const std::string& s) {
  for (an::DsphKind k :
       {an::DsphKind::detect, an::DsphKind::measuretool_elevation,
        an::DsphKind::measuretool_velocity, an::DsphKind::gauge_swl, an::DsphKind::gauge_vel,
        an::DsphKind::gauge_maxz, an::DsphKind::floating_info, an::DsphKind::chrono_exchange,
        an::DsphKind::moordyn_tension, an::DsphKind::generic_semicolon})
    if (an::to_string(k) == s) return k;
  throw std::invalid_argument("kind: unknown DualSPHysics output \"" + s +
                              "\" (detect, measuretool_elevation, measuretool_velocity, "
                              "gauge_swl, gauge_vel, gauge_maxz, floating_info, chrono_exchange, "
                              "moordyn_tension, generic_semicolon)");
}

an::CsvOptions csv_options(const std::optional<std::string>& delimiter,
                           const std::string& time_column, const std::vector<std::string>& columns,
                           const std::string& units_row, double time_scale) {
  an::CsvOptions o;
  if (delimiter) {
    if (*delimiter == "\\t" || *delimiter == "\t")
      o.delimiter = '\t';
    else if (*delimiter == "," || *delimiter == ";")
      o.delimiter = (*delimiter)[0];
    else
      throw std::invalid_argument("delimiter: expected \",\", \";\" or \"\\t\", got \"" +
                                  *delimiter + "\"");
  }
  o.time_column = time_column;
  o.columns = columns;
  if (units_row == "detect")
    o.units_row = an::CsvOptions::UnitsRow::detect;
  else if (units_row == "present")
    o.units_row = an::CsvOptions::UnitsRow::present;
  else if (units_row == "absent")
    o.units_row = an::CsvOptions::UnitsRow::absent;
  else
    throw std::invalid_argument("units_row: expected detect, present or absent, got \"" +
                                units_row + "\"");
  o.time_scale = time_scale;
  return o;
}

an::DatOptions dat_options(const std::string& mapping, double time_scale,
                           const std::string& decimal) {
  an::DatOptions o = an::parse_dat_mapping(mapping);
  if (time_scale != 1.0) o.time_scale = time_scale;
  if (decimal == "point")
    o.decimal = an::DatOptions::Decimal::point;
  else if (decimal == "comma")
    o.decimal = an::DatOptions::Decimal::comma;
  else if (decimal != "detect")
    throw std::invalid_argument("decimal: expected detect, point or comma, got \"" + decimal +
                                "\"");
  return o;
}

void bind_series(py::module_& m) {
  py::class_<an::Channel>(m, "Channel", "One measured quantity on the series' time base.")
      .def_readonly("name", &an::Channel::name, "as in the file's header")
      .def_readonly("unit", &an::Channel::unit, "e.g. m, m/s, N ('' when the file gives none)")
      .def_property_readonly(
          "values",
          [](py::object self) { return view(self.cast<const an::Channel&>().values, self); },
          "one value per time sample [unit] (read-only view, no copy)")
      .def_property_readonly(
          "position",
          [](py::object self) { return view(self.cast<const an::Channel&>().position, self); },
          "probe position (x, y, z) [m] when the file gives it, else empty")
      .def("__repr__", [](const an::Channel& c) {
        return "Channel(" + c.name + (c.unit.empty() ? "" : " [" + c.unit + "]") + ", " +
               std::to_string(c.values.size()) + " values)";
      });
  py::class_<an::TimeSeries>(
      m, "TimeSeries",
      "A time base t [s] and named channels with units, as read from a "
      "file. `to_dataframe()` (pandas) and `to_dict()` in wavetank.analysis.")
      .def_readonly("source", &an::TimeSeries::source, "the file it came from")
      .def_property_readonly(
          "time",
          [](py::object self) { return view(self.cast<const an::TimeSeries&>().time, self); },
          "t [s], strictly increasing (read-only view, no copy)")
      .def_property_readonly(
          "channels",
          [](py::object self) {
            py::list out;
            const auto& ts = self.cast<const an::TimeSeries&>();
            for (const an::Channel& c : ts.channels)
              out.append(py::cast(c, py::return_value_policy::reference_internal, self));
            return out;
          },
          "the channels, in file order")
      .def_readonly("notes", &an::TimeSeries::notes, "what the reader did")
      .def_readonly("format", &an::TimeSeries::format, "csv, dat or the DualSPHysics kind")
      .def("__len__", &an::TimeSeries::size)
      .def(
          "channel",
          [](const an::TimeSeries& ts, const std::string& spec) -> const an::Channel& {
            return ts.select(spec);
          },
          py::return_value_policy::reference_internal, "spec"_a,
          "Channel by name (exact, case-insensitive, 'name [unit]') or by 0-based index when\n"
          "`spec` is all digits; raises InputError listing the names.")
      .def("__repr__", [](const an::TimeSeries& ts) {
        return "TimeSeries(" + ts.source + ", " + ts.format + ", " + std::to_string(ts.size()) +
               " samples, " + std::to_string(ts.channels.size()) + " channels)";
      });

  m.def(
      "read_csv",
      [](const std::string& path, std::optional<std::string> delimiter,
         const std::string& time_column, const std::vector<std::string>& columns,
         const std::string& units_row, double time_scale) {
        const an::CsvOptions o =
            csv_options(delimiter, time_column, columns, units_row, time_scale);
        py::gil_scoped_release nogil;
        return an::read_csv(path, o);
      },
      "path"_a, py::kw_only(), "delimiter"_a = py::none(), "time_column"_a = "",
      "columns"_a = std::vector<std::string>{}, "units_row"_a = "detect", "time_scale"_a = 1.0,
      "Reads a delimited text file with one header line ('name' or 'name [unit]' cells):\n"
      "delimiter ',', ';' or '\\t' (None: detected), time_column by name or index (default\n"
      "'time'/'t', else the first), columns to keep, units_row detect/present/absent,\n"
      "time_scale to seconds. Errors name FILE:LINE:COLUMN.");
  m.def(
      "read_csv_text",
      [](const std::string& text, const std::string& name, std::optional<std::string> delimiter,
         const std::string& time_column, const std::vector<std::string>& columns,
         const std::string& units_row, double time_scale) {
        const an::CsvOptions o =
            csv_options(delimiter, time_column, columns, units_row, time_scale);
        py::gil_scoped_release nogil;
        return an::read_csv_text(name, text, o);
      },
      "text"_a, py::kw_only(), "name"_a = "<text>", "delimiter"_a = py::none(),
      "time_column"_a = "", "columns"_a = std::vector<std::string>{}, "units_row"_a = "detect",
      "time_scale"_a = 1.0,
      "As read_csv, from text in memory; `name` stands for the file in messages.");
  m.def(
      "read_dualsphysics",
      [](const std::string& path, const std::string& kind) {
        const an::DsphKind k = parse_kind(kind);
        py::gil_scoped_release nogil;
        return an::read_dualsphysics(path, k);
      },
      "path"_a, "kind"_a = "detect",
      "Reads a DualSPHysics CSV output: MeasureTool (elevation, velocity), GaugesSWL/Vel/MaxZ,\n"
      "FloatingInfo, ChronoExchange, MoorDynPlus tensions ('kind', default detected from the\n"
      "header). MeasureTool probe positions go to Channel.position [m].");
  m.def(
      "read_wavemaker_dat",
      [](const std::string& path, const std::string& columns, double time_scale,
         const std::string& decimal) {
        const an::DatOptions o = dat_options(columns, time_scale, decimal);
        py::gil_scoped_release nogil;
        return an::read_wavemaker_dat(path, o);
      },
      "path"_a, "columns"_a, py::kw_only(), "time_scale"_a = 1.0, "decimal"_a = "detect",
      "Reads a wavemaker acquisition .dat (whitespace-separated numbers after optional header\n"
      "lines); `columns` maps fields as the CLI's --dat-columns, e.g.\n"
      "'time=0,paddle=1:m,eta=2:cm*0.01'; decimal detect/point/comma.");
  m.def(
      "read_series",
      [](const std::string& path, const std::string& format, const std::string& dat_columns,
         const std::string& time_column) {
        an::FileFormat f = an::FileFormat::detect;
        if (format == "csv")
          f = an::FileFormat::csv;
        else if (format == "dsph" || format == "dualsphysics")
          f = an::FileFormat::dualsphysics;
        else if (format == "dat")
          f = an::FileFormat::dat;
        else if (format != "auto" && format != "detect")
          throw std::invalid_argument("format: expected auto, csv, dsph or dat, got \"" + format +
                                      "\"");
        an::CsvOptions csv;
        csv.time_column = time_column;
        an::DatOptions dat;
        if (!dat_columns.empty()) dat = an::parse_dat_mapping(dat_columns);
        py::gil_scoped_release nogil;
        return an::read_series(path, f, csv, dat);
      },
      "path"_a, py::kw_only(), "format"_a = "auto", "dat_columns"_a = "", "time_column"_a = "",
      "Reads any series file (as the CLI's analysis commands): .dat by extension (needs\n"
      "dat_columns), DualSPHysics by its header, else CSV.");
  m.def(
      "window",
      [](const Array& t, const Array& x, double t0, double t1) {
        an::Signal s = an::window(to_vector(t, "t"), to_vector(x, "x"), t0, t1);
        return py::make_tuple(take(std::move(s.t)), take(std::move(s.x)));
      },
      "t"_a, "x"_a, "t0"_a, "t1"_a, "The samples with t0 <= t <= t1 [s]: (t, x) arrays.");
}

void bind_reflection(py::module_& m) {
  py::class_<an::FrequencyComponent>(m, "FrequencyComponent")
      .def_readonly("frequency", &an::FrequencyComponent::frequency, "[Hz]")
      .def_readonly("incident_amplitude", &an::FrequencyComponent::incident_amplitude, "a_I [m]")
      .def_readonly("reflected_amplitude", &an::FrequencyComponent::reflected_amplitude, "a_R [m]")
      .def_readonly("kr", &an::FrequencyComponent::kr, "a_R / a_I [-]");
  py::class_<an::ReflectionResult>(m, "ReflectionResult",
                                   "Incident and reflected waves separated from gauges.")
      .def_readonly("method", &an::ReflectionResult::method, "the method used (after auto)")
      .def_readonly("kr", &an::ReflectionResult::kr, "K_R = H_r / H_i [-]")
      .def_property_readonly(
          "K_R", [](const an::ReflectionResult& r) { return r.kr; },
          "K_R = H_r / H_i [-] (alias of kr)")
      .def_readonly("incident_height", &an::ReflectionResult::incident_height, "H_i [m]")
      .def_readonly("reflected_height", &an::ReflectionResult::reflected_height, "H_r [m]")
      .def_readonly("period", &an::ReflectionResult::period, "T used [s]")
      .def_readonly("wavelength", &an::ReflectionResult::wavelength, "L at that period [m]")
      .def_readonly("regular", &an::ReflectionResult::regular)
      .def_readonly("per_frequency", &an::ReflectionResult::per_frequency)
      .def_readonly("gauge_heights", &an::ReflectionResult::gauge_heights, "Healy: H per gauge [m]")
      .def_readonly("hmax", &an::ReflectionResult::hmax, "Healy: envelope max [m]")
      .def_readonly("hmin", &an::ReflectionResult::hmin, "Healy: envelope min [m]")
      .def_readonly("kr_raw", &an::ReflectionResult::kr_raw, "Healy: raw max/min K_R [-]")
      .def_readonly("kr_fit", &an::ReflectionResult::kr_fit, "Healy: envelope-fit K_R [-]")
      .def_readonly("envelope_x", &an::ReflectionResult::envelope_x, "[m]")
      .def_readonly("envelope_h", &an::ReflectionResult::envelope_h, "[m]")
      .def_readonly("validity", &an::ReflectionResult::validity, "spacing checks")
      .def_readonly("warnings", &an::ReflectionResult::warnings)
      .def("__repr__", [](const an::ReflectionResult& r) {
        return "ReflectionResult(method=" + r.method + ", K_R=" + std::to_string(r.kr) +
               ", H_i=" + std::to_string(r.incident_height) +
               " m, H_r=" + std::to_string(r.reflected_height) + " m)";
      });
  m.def(
      "reflection",
      [](const std::vector<double>& x, py::object t, py::object eta, double depth,
         std::optional<double> period, const std::string& method, double gravity,
         double energy_fraction, bool healy_raw) {
        // eta: a 2-D array (one row per gauge) or a sequence of 1-D arrays; t: one 1-D time
        // base shared by all gauges, or one per gauge.
        std::vector<std::vector<double>> etas, ts;
        for (py::handle e : eta) etas.push_back(to_vector(e.cast<Array>(), "eta"));
        // One time base per gauge: a 2-D array, or a sequence whose items are arrays or
        // sequences themselves (records of different lengths allowed).
        bool per_gauge = false;
        if (py::isinstance<py::array>(t)) {
          per_gauge = t.cast<py::array>().ndim() == 2;
        } else if (py::isinstance<py::sequence>(t) && py::len(t) > 0) {
          const py::object first = t[py::int_(0)];
          per_gauge = py::isinstance<py::array>(first) || py::isinstance<py::sequence>(first);
        }
        if (per_gauge) {
          for (py::handle ti : t) ts.push_back(to_vector(ti.cast<Array>(), "t"));
        } else {
          ts.assign(etas.size(), to_vector(t.cast<Array>(), "t"));
        }
        if (x.size() != etas.size() || ts.size() != etas.size())
          throw std::invalid_argument("reflection: " + std::to_string(x.size()) +
                                      " gauge positions x, " + std::to_string(etas.size()) +
                                      " records eta and " + std::to_string(ts.size()) +
                                      " time bases t: they must match");
        std::vector<an::Gauge> g;
        for (std::size_t j = 0; j < x.size(); ++j) {
          if (ts[j].size() != etas[j].size())
            throw std::invalid_argument("reflection: gauge " + std::to_string(j) + " has " +
                                        std::to_string(ts[j].size()) + " times for " +
                                        std::to_string(etas[j].size()) + " values");
          g.push_back({x[j], {std::move(ts[j]), std::move(etas[j])}});
        }
        an::ReflectionOptions o;
        o.depth = depth;
        o.period = period;
        o.gravity = gravity;
        o.energy_fraction = energy_fraction;
        const an::ReflectionMethod mt = an::parse_reflection_method(method);
        py::gil_scoped_release nogil;
        return mt == an::ReflectionMethod::healy ? an::healy(g, o, healy_raw)
                                                 : an::reflection(g, mt, o);
      },
      "x"_a, "t"_a, "eta"_a, py::kw_only(), "depth"_a, "period"_a = py::none(), "method"_a = "auto",
      "gravity"_a = 9.81, "energy_fraction"_a = 0.01, "healy_raw"_a = false,
      "Separates incident and reflected waves: gauge positions x [m] (increasing in the\n"
      "incident direction), time t [s] (one array for all gauges or one per gauge), eta [m]\n"
      "(2-D, one row per gauge, or a list), still-water depth [m], period [s] (None:\n"
      "irregular, per frequency). method: healy (Healy 1953), goda (Goda & Suzuki 1976),\n"
      "mansard-funke (Mansard & Funke 1980), zelt (Zelt & Skjelbreia 1992) or auto\n"
      "(2 gauges: goda, 3: mansard-funke, more: zelt). healy_raw: Healy's raw max/min K_R.");
}

void bind_decay(py::module_& m) {
  py::class_<an::Extremum>(m, "Extremum")
      .def_readonly("t", &an::Extremum::t, "[s]")
      .def_readonly("x", &an::Extremum::x, "[unit]")
      .def_readonly("maximum", &an::Extremum::maximum);
  py::class_<an::FitParameter>(m, "FitParameter", "A fitted value and its 95 % half-width.")
      .def_readonly("value", &an::FitParameter::value)
      .def_readonly("ci95", &an::FitParameter::ci95)
      .def("__repr__", [](const an::FitParameter& p) {
        return std::to_string(p.value) + " +- " + std::to_string(p.ci95);
      });
  py::class_<an::DampedSineFit>(m, "DampedSineFit",
                                "x = offset + A exp(-sigma (t - t0)) cos(omega_d (t - t0) + phi)")
      .def_readonly("t0", &an::DampedSineFit::t0, "[s]")
      .def_readonly("amplitude", &an::DampedSineFit::amplitude, "A [unit]")
      .def_readonly("decay_rate", &an::DampedSineFit::decay_rate, "sigma [1/s]")
      .def_readonly("omega_d", &an::DampedSineFit::omega_d, "[rad/s]")
      .def_readonly("phase", &an::DampedSineFit::phase, "[rad]")
      .def_readonly("offset", &an::DampedSineFit::offset, "[unit]")
      .def_readonly("damped_period", &an::DampedSineFit::damped_period, "T_d [s]")
      .def_readonly("damping_ratio", &an::DampedSineFit::damping_ratio, "zeta [-]")
      .def_readonly("natural_period", &an::DampedSineFit::natural_period, "T_n [s]")
      .def_readonly("rms_residual", &an::DampedSineFit::rms_residual, "[unit]")
      .def_readonly("iterations", &an::DampedSineFit::iterations)
      .def_readonly("converged", &an::DampedSineFit::converged);
  py::class_<an::DecayResult>(m, "DecayResult", "A free-decay test's analysis.")
      .def_readonly("equilibrium", &an::DecayResult::equilibrium, "rest level [unit]")
      .def_readonly("extrema", &an::DecayResult::extrema)
      .def_readonly("crossings", &an::DecayResult::crossings, "[s]")
      .def_readonly("period_peaks", &an::DecayResult::period_peaks, "T_d from extrema [s]")
      .def_readonly("period_crossings", &an::DecayResult::period_crossings, "[s]")
      .def_readonly("period_fit", &an::DecayResult::period_fit, "[s]")
      .def_readonly("damped_period", &an::DecayResult::damped_period, "best T_d [s]")
      .def_readonly("log_decrement", &an::DecayResult::log_decrement, "delta [-]")
      .def_readonly("damping_ratio_logdec", &an::DecayResult::damping_ratio_logdec, "[-]")
      .def_readonly("damping_ratio", &an::DecayResult::damping_ratio, "best zeta [-]")
      .def_readonly("natural_period", &an::DecayResult::natural_period, "T_n [s]")
      .def_readonly("fit", &an::DecayResult::fit)
      .def_readonly("total_mass", &an::DecayResult::total_mass, "m + m_a [kg] or None")
      .def_readonly("critical_damping", &an::DecayResult::critical_damping, "[N s/m] or None")
      .def_readonly("damping_coefficient", &an::DecayResult::damping_coefficient, "[N s/m] or None")
      .def_readonly("stiffness", &an::DecayResult::stiffness, "[N/m] or None")
      .def_readonly("warnings", &an::DecayResult::warnings);
  m.def(
      "decay",
      [](const Array& t, const Array& x, std::optional<double> mass,
         std::optional<double> added_mass) {
        an::Signal s = signal(t, x);
        an::DecayOptions o{mass, added_mass};
        py::gil_scoped_release nogil;
        return an::analyse_decay(s, o);
      },
      "t"_a, "x"_a, py::kw_only(), "mass"_a = py::none(), "added_mass"_a = py::none(),
      "Analyses a free decay t [s], x [unit] (windowed from the release): T_d by peaks,\n"
      "crossings and a damped-sine fit, log decrement, zeta, T_n; with mass [kg] (and\n"
      "added_mass [kg]) the damping [N s/m] and stiffness [N/m].");
  m.def(
      "sphere_release_decay",
      [](const wavetheory::FloatingSphere& f, double release, const Array& times,
         std::optional<double> mass, std::optional<double> added_mass) {
        const std::vector<double> tv = to_vector(times, "times");
        an::DecayOptions o{mass, added_mass};
        an::SphereReleaseDecay r;
        {
          py::gil_scoped_release nogil;
          r = an::analyse_sphere_release(f, release, tv, o);
        }
        return py::make_tuple(take(std::move(r.series.t)), take(std::move(r.series.x)),
                              std::move(r.decay));
      },
      "sphere"_a, "release"_a, "times"_a, py::kw_only(), "mass"_a = py::none(),
      "added_mass"_a = py::none(),
      "The large-amplitude sphere model released `release` [m] above equilibrium, sampled at\n"
      "`times` [s]: (t [s], z [m], DecayResult).");
}

void bind_spectrum(py::module_& m) {
  py::class_<an::Spectrum>(m, "Spectrum", "One-sided PSD S(f) [unit^2/Hz].")
      .def_property_readonly(
          "frequency",
          [](py::object self) { return view(self.cast<const an::Spectrum&>().frequency, self); },
          "f_k [Hz]")
      .def_property_readonly(
          "density",
          [](py::object self) { return view(self.cast<const an::Spectrum&>().density, self); },
          "S(f_k) [unit^2/Hz]")
      .def_readonly("df", &an::Spectrum::df, "[Hz]")
      .def_readonly("dt", &an::Spectrum::dt, "sampling interval used [s]")
      .def_readonly("method", &an::Spectrum::method, "periodogram or welch")
      .def_property_readonly("window",
                             [](const an::Spectrum& s) { return an::to_string(s.window); })
      .def_readonly("segments", &an::Spectrum::segments)
      .def_readonly("resampled", &an::Spectrum::resampled)
      .def_readonly("warnings", &an::Spectrum::warnings)
      .def(
          "parameters",
          [](const an::Spectrum& s, double fmin, double fmax) {
            const an::SpectralParameters p = an::spectral_parameters(s, fmin, fmax);
            return py::dict("m0"_a = p.m0, "m1"_a = p.m1, "m2"_a = p.m2, "hm0"_a = p.hm0,
                            "fp"_a = p.fp, "tp"_a = p.tp, "tm01"_a = p.tm01, "tm02"_a = p.tm02);
          },
          "fmin"_a = 0.0, "fmax"_a = std::numeric_limits<double>::infinity(),
          "Spectral parameters over [fmin, fmax] [Hz]: m0 [unit^2], m1, m2, hm0 [unit], fp\n"
          "[Hz], tp, tm01, tm02 [s] (IAHR/PIANC 1986).");
  m.def(
      "periodogram",
      [](const Array& t, const Array& x, const std::string& window) {
        an::Signal s = signal(t, x);
        const an::Window w = an::parse_window(window);
        py::gil_scoped_release nogil;
        return an::periodogram(s, w);
      },
      "t"_a, "x"_a, "window"_a = "rectangular",
      "Periodogram of t [s], x [unit]; window rectangular, hann, hamming or blackman.");
  m.def(
      "welch",
      [](const Array& t, const Array& x, std::size_t segment, const std::string& window,
         double overlap) {
        an::Signal s = signal(t, x);
        const an::Window w = an::parse_window(window);
        py::gil_scoped_release nogil;
        return an::welch(s, segment, w, overlap);
      },
      "t"_a, "x"_a, "segment_length"_a = 0, "window"_a = "hann", "overlap"_a = 0.5,
      "Welch (1967) PSD: segments of segment_length samples (0: N/4), overlap 0..0.9.");
}

void bind_waves_compare(py::module_& m) {
  py::class_<an::WaveStatistics>(m, "WaveStatistics", "Zero-crossing wave statistics.")
      .def_property_readonly("crossing",
                             [](const an::WaveStatistics& w) {
                               return w.crossing == an::Crossing::up ? "up" : "down";
                             })
      .def_readonly("level", &an::WaveStatistics::level, "[unit]")
      .def_property_readonly("start_times",
                             [](py::object self) {
                               return view(self.cast<const an::WaveStatistics&>().start_times,
                                           self);
                             })
      .def_property_readonly("heights",
                             [](py::object self) {
                               return view(self.cast<const an::WaveStatistics&>().heights, self);
                             })
      .def_property_readonly("periods",
                             [](py::object self) {
                               return view(self.cast<const an::WaveStatistics&>().periods, self);
                             })
      .def_readonly("count", &an::WaveStatistics::count)
      .def_readonly("mean_height", &an::WaveStatistics::mean_height, "[unit]")
      .def_readonly("h_rms", &an::WaveStatistics::h_rms, "[unit]")
      .def_readonly("h13", &an::WaveStatistics::h13, "H1/3 [unit]")
      .def_readonly("hmax", &an::WaveStatistics::hmax, "[unit]")
      .def_readonly("tz", &an::WaveStatistics::tz, "[s]")
      .def_readonly("t13", &an::WaveStatistics::t13, "[s]")
      .def_readonly("warnings", &an::WaveStatistics::warnings);
  m.def(
      "zero_crossing",
      [](const Array& t, const Array& x, const std::string& crossing) {
        an::Signal s = signal(t, x);
        if (crossing != "up" && crossing != "down")
          throw std::invalid_argument("crossing: expected up or down, got \"" + crossing + "\"");
        py::gil_scoped_release nogil;
        return an::zero_crossing(s, crossing == "up" ? an::Crossing::up : an::Crossing::down);
      },
      "t"_a, "x"_a, "crossing"_a = "up",
      "Zero-crossing statistics of t [s], x [unit] (IAHR/PIANC 1986; Goda 2000 sec. 2.2).");
  m.def(
      "harmonic_fit",
      [](const Array& t, const Array& x, double frequency, int orders) {
        an::Signal s = signal(t, x);
        an::HarmonicFit f;
        {
          py::gil_scoped_release nogil;
          f = an::harmonic_fit(s, frequency, orders);
        }
        py::list h;
        for (const an::Harmonic& k : f.harmonics)
          h.append(py::dict("order"_a = k.order, "frequency"_a = k.frequency,
                            "amplitude"_a = k.amplitude, "phase"_a = k.phase));
        return py::dict("mean"_a = f.mean, "harmonics"_a = h, "rms_residual"_a = f.rms_residual);
      },
      "t"_a, "x"_a, "frequency"_a, "orders"_a = 3,
      "Least squares x = mean + sum A_n cos(2 pi n f t - phi_n), f [Hz]: a dict of mean,\n"
      "harmonics (order, frequency [Hz], amplitude [unit], phase [rad]) and rms_residual.");

  py::class_<an::ComparisonMetrics>(m, "ComparisonMetrics", "Agreement of model with reference.")
      .def_readonly("t0", &an::ComparisonMetrics::t0, "[s]")
      .def_readonly("t1", &an::ComparisonMetrics::t1, "[s]")
      .def_readonly("samples", &an::ComparisonMetrics::samples)
      .def_readonly("period", &an::ComparisonMetrics::period, "[s]")
      .def_readonly("lag", &an::ComparisonMetrics::lag, "model(t) ~ reference(t - lag) [s]")
      .def_readonly("amplitude_ratio", &an::ComparisonMetrics::amplitude_ratio, "[-]")
      .def_readonly("phase_error_deg", &an::ComparisonMetrics::phase_error_deg, "[deg]")
      .def_readonly("phase_error_fraction", &an::ComparisonMetrics::phase_error_fraction, "[-]")
      .def_readonly("rmse", &an::ComparisonMetrics::rmse, "[unit]")
      .def_readonly("nrmse", &an::ComparisonMetrics::nrmse, "[-]")
      .def_readonly("correlation", &an::ComparisonMetrics::correlation, "Pearson r [-]")
      .def_readonly("skill", &an::ComparisonMetrics::skill, "Willmott d [-]")
      .def_readonly("drift_rate_reference", &an::ComparisonMetrics::drift_rate_reference,
                    "[unit/s]")
      .def_readonly("drift_rate_model", &an::ComparisonMetrics::drift_rate_model, "[unit/s]")
      .def_readonly("resampled", &an::ComparisonMetrics::resampled)
      .def_readonly("warnings", &an::ComparisonMetrics::warnings);
  m.def(
      "compare",
      [](const Array& t_ref, const Array& x_ref, const Array& t_model, const Array& x_model,
         std::optional<double> t0, std::optional<double> t1, std::optional<double> period,
         std::optional<double> max_lag) {
        an::Signal r = signal(t_ref, x_ref), mo = signal(t_model, x_model);
        an::CompareOptions o;
        o.t0 = t0;
        o.t1 = t1;
        o.period = period;
        o.max_lag = max_lag;
        py::gil_scoped_release nogil;
        return an::compare(r, mo, o);
      },
      "t_ref"_a, "x_ref"_a, "t_model"_a, "x_model"_a, py::kw_only(), "t0"_a = py::none(),
      "t1"_a = py::none(), "period"_a = py::none(), "max_lag"_a = py::none(),
      "Metrics of the model against the reference on the reference's samples in [t0, t1]\n"
      "[s]: lag [s], amplitude ratio, phase error [deg], rmse, nrmse, correlation, Willmott\n"
      "skill, drift rates.");
}

}  // namespace

void bind_analysis(py::module_& m) {
  bind_series(m);
  bind_reflection(m);
  bind_decay(m);
  bind_spectrum(m);
  bind_waves_compare(m);
}

}  // namespace wavetank::python
