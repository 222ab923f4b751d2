// The time loop of `wavetank run`, for both backends: advances the backend in batches and
// writes series, snapshots and checkpoints on their schedules (DESIGN.md step 8).
#include "wavetank/solver/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <string>

#include <fmt/core.h>

#include "wavetank/solver/awas.hpp"
#include "wavetank/solver/gauges.hpp"
#include "wavetank/solver/io/body_series.hpp"
#include "wavetank/solver/io/excluded_series.hpp"
#include "wavetank/solver/io/gauge_files.hpp"
#include "wavetank/solver/io/pvd_collection.hpp"
#include "wavetank/solver/io/run_files.hpp"
#include "wavetank/solver/io/save_dt.hpp"
#include "wavetank/solver/io/vtu_writer.hpp"
#include "wavetank/solver/mooring/mooring_system.hpp"
#include "wavetank/solver/mooring/tension_csv.hpp"
#include "wavetank/solver/mooring/vtk_lines.hpp"
#include "wavetank/solver/output_times.hpp"
#include "wavetank/solver/physics/eos.hpp"
#include "wavetank/solver/stop.hpp"

namespace wavetank::solver {

namespace fs = std::filesystem;

namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

/// The gauges of a run: the case's and the options' elevation gauges, then the velocity
/// probes, in this order in Backend::readings().
struct Series {
  std::vector<Gauge> elevation;  ///< swl and maxz gauges
  std::vector<Gauge> probes;     ///< velocity
  std::vector<Gauge> all() const {
    std::vector<Gauge> a = elevation;
    a.insert(a.end(), probes.begin(), probes.end());
    return a;
  }
};

Series make_series(const Case& c, const RunOptions& o) {
  Series se;
  for (const Gauge& g : c.gauges)
    (g.type == Gauge::Type::velocity ? se.probes : se.elevation).push_back(g);
  for (const Vec3& p : o.extra_gauges) {
    Gauge g = vertical_gauge(c, p);
    g.name = "gauge_x" + num(p[0]);
    se.elevation.push_back(g);
  }
  for (const Vec3& p : o.extra_probes) {
    Gauge g;
    g.type = Gauge::Type::velocity;
    g.point0 = p;
    se.probes.push_back(g);
  }
  return se;
}

/// "x=1.035 z=-0.05": spaces, not commas, so that a CSV reader keeps the name in one column.
std::string where(const Vec3& p, bool two_d, bool with_z) {
  std::string s = "x=" + num(p[0]);
  if (!two_d) s += " y=" + num(p[1]);
  if (with_z) s += " z=" + num(p[2]);
  return s;
}

std::string gauge_header(const Series& se, bool two_d) {
  std::string h = "t [s]";
  for (const Gauge& g : se.elevation) {
    const std::string w = where(g.point0, two_d, false);
    const std::string q = g.type == Gauge::Type::maxz ? "zmax" : "eta";
    h += "," + q + "(" + w + ") [m]," + q + "_peak(" + w + ") [m]";
  }
  return h;
}

std::string probe_header(const Series& se, bool two_d) {
  std::string h = "t [s]";
  for (const Gauge& g : se.probes) {
    const std::string w = where(g.point0, two_d, true);
    h += ",u(" + w + ") [m/s]";
    if (!two_d) h += ",v(" + w + ") [m/s]";
    h += ",w(" + w + ") [m/s],speed_peak(" + w + ") [m/s]";
  }
  return h;
}

/// The run's block of checkpoint.bin, after the backend's: the output schedule and the
/// gauges' peaks of the interval in progress.
struct Schedule {
  double next_out = 0.0;       ///< [s]
  std::uint64_t snapshot = 0;  ///< index of the next snapshot
};

constexpr char kRunMagic[8] = {'W', 'T', 'R', 'U', 'N', 'C', 'K', '2'};

void write_checkpoint_file(const fs::path& out, const Backend& b, const Schedule& sch,
                           const AwasController& awas, const io::SaveDtWriter* save_dt) {
  const fs::path tmp = out / "checkpoint.bin.tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("checkpoint: cannot write " + tmp.string());
    b.save(f);
    std::vector<double> peaks;
    for (const GaugeReading& r : b.readings()) peaks.push_back(r.peak);
    const std::uint64_t np = peaks.size();
    f.write(kRunMagic, sizeof kRunMagic);
    f.write(reinterpret_cast<const char*>(&sch.next_out), sizeof sch.next_out);
    f.write(reinterpret_cast<const char*>(&sch.snapshot), sizeof sch.snapshot);
    f.write(reinterpret_cast<const char*>(&np), sizeof np);
    if (np > 0)
      f.write(reinterpret_cast<const char*>(peaks.data()), std::streamsize(np * sizeof(double)));
    if (!awas.empty()) awas.save(f);
    if (save_dt) save_dt->save(f);
    if (!f) throw std::runtime_error("checkpoint: write failed: " + tmp.string());
  }
  fs::rename(tmp, out / "checkpoint.bin");
}

Schedule read_checkpoint_file(const fs::path& out, Backend& b, AwasController& awas,
                              io::SaveDtWriter* save_dt) {
  const fs::path file = out / "checkpoint.bin";
  std::ifstream f(file, std::ios::binary);
  if (!f) throw std::runtime_error("resume: no checkpoint at " + file.string());
  try {
    b.load(f);
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
  char magic[8];
  f.read(magic, sizeof magic);
  if (!f || std::memcmp(magic, kRunMagic, sizeof magic) != 0)
    throw std::runtime_error(file.string() + ": the run block of the checkpoint is missing");
  Schedule sch;
  std::uint64_t np = 0;
  f.read(reinterpret_cast<char*>(&sch.next_out), sizeof sch.next_out);
  f.read(reinterpret_cast<char*>(&sch.snapshot), sizeof sch.snapshot);
  f.read(reinterpret_cast<char*>(&np), sizeof np);
  const std::size_t ng = b.readings().size();
  if (!f || np != ng)
    throw std::runtime_error(file.string() + ": written with " + std::to_string(np) +
                             " gauges and probes, this run has " + std::to_string(ng));
  std::vector<double> peaks(np);
  if (np > 0) f.read(reinterpret_cast<char*>(peaks.data()), std::streamsize(np * sizeof(double)));
  if (!f) throw std::runtime_error(file.string() + ": the run block is truncated");
  b.set_peaks(peaks);
  if (!awas.empty()) {
    try {
      awas.load(f);
    } catch (const std::exception& e) {
      throw std::runtime_error(file.string() + ": " + e.what());
    }
    b.set_motion_corrections(awas.corrections());
  }
  if (save_dt) {
    try {
      save_dt->load(f);
    } catch (const std::exception& e) {
      throw std::runtime_error(file.string() + ": " + e.what());
    }
  }
  return sch;
}

/// Writes snapshots/part_NNNN.vtu at the backend's time and lists it in `pvd` with that time.
void write_snapshot(const fs::path& out, const Backend& b, std::uint64_t index,
                    io::PvdCollection& pvd) {
  namespace nm = io::vtu_names;
  const ParticleState& s = b.state();
  const std::size_t n = s.size();
  std::vector<Vec3> pos(n), vel(n);
  std::vector<double> press(n);
  std::vector<std::uint8_t> kind(n);
  const auto& k = b.case_def().constants;
  const physics::TaitEos<double> eos(k.rho0, k.c0, k.gamma, k.b);
  for (std::size_t i = 0; i < n; ++i) {
    pos[i] = {s.x[i], s.y[i], s.z[i]};
    vel[i] = {s.vx[i], s.vy[i], s.vz[i]};
    press[i] = eos.pressure(s.rho[i]);
    kind[i] = std::uint8_t(s.kind[i]);
  }
  char name[32];
  std::snprintf(name, sizeof name, "part_%04llu.vtu", static_cast<unsigned long long>(index));
  // Written under a temporary name and renamed: a snapshot cut short (signal, full disk) never
  // looks like a complete one.
  const fs::path file = out / "snapshots" / name, tmp = file.string() + ".tmp";
  const double t = b.time();
  io::write_vtu(tmp, pos,
                {{nm::kId, std::span<const std::uint32_t>(s.id)},
                 {nm::kDensity, std::span<const double>(s.rho)},
                 {nm::kPressure, std::span<const double>(press)},
                 {nm::kType, std::span<const std::uint8_t>(kind)},
                 {nm::kMk, std::span<const std::uint32_t>(s.mk)}},
                {{nm::kVelocity, vel}}, io::VtuEncoding::base64, &t);
  fs::rename(tmp, file);
  pvd.add(index, t, std::string("snapshots/") + name);
}

/// The run's CSV files, opened for a new run (headers) or a resumed one (rows after the
/// checkpoint's time dropped).
struct Outputs {
  std::ofstream gauges, probes, bodies, lines, excluded, awas;
  io::GaugeFiles gauge_files;  ///< the force and mesh gauges' files
  Outputs(const fs::path& out, const Series& se, const Backend& b, const AwasController& ac,
          bool resume, double t)
      : gauge_files(out, b.case_def(), resume, t) {
    const bool two_d = b.case_def().two_d;
    const FloatingBodies& fb = b.bodies();
    const bool with_bodies = !fb.empty(), with_lines = fb.moorings() != nullptr;
    const fs::path gfile = out / "gauges.csv", pfile = out / "probes.csv";
    const fs::path bfile = out / "bodies.csv", mfile = out / "mooring.csv";
    const fs::path afile = out / "awas.csv";
    if (resume) {
      if (!ac.empty()) io::truncate_rows_after(afile, t);
      io::truncate_rows_after(gfile, t);
      io::truncate_rows_after(pfile, t);
      if (with_bodies) io::truncate_rows_after(bfile, t);
      if (with_lines) io::truncate_rows_after(mfile, t);
    } else {
      std::ofstream(gfile, std::ios::trunc) << gauge_header(se, two_d) << '\n';
      std::ofstream(pfile, std::ios::trunc) << probe_header(se, two_d) << '\n';
      if (with_bodies) std::ofstream(bfile, std::ios::trunc) << io::bodies_header(fb) << '\n';
      if (with_lines)
        std::ofstream(mfile, std::ios::trunc) << mooring::tensions_header(*fb.moorings()) << '\n';
      if (!ac.empty()) std::ofstream(afile, std::ios::trunc) << ac.csv_header() << '\n';
    }
    gauges.open(gfile, std::ios::app);
    probes.open(pfile, std::ios::app);
    if (!gauges || !probes) throw std::runtime_error("run: cannot write " + gfile.string());
    if (with_bodies) bodies.open(bfile, std::ios::app);
    if (with_lines) lines.open(mfile, std::ios::app);
    if ((with_bodies && !bodies) || (with_lines && !lines))
      throw std::runtime_error("run: cannot write " + bfile.string());
    if (!ac.empty()) {
      awas.open(afile, std::ios::app);
      if (!awas) throw std::runtime_error("run: cannot write " + afile.string());
    }
    // Rows up to the checkpoint are the particles it no longer holds: kept, as gauges.csv's.
    excluded = io::open_excluded_log(out, resume, t);
    for (std::ofstream* f : {&gauges, &probes, &bodies, &lines, &awas}) f->precision(9);
  }
  /// io::check_series after a batch of steps: a stream that failed stops the run.
  void check(const fs::path& out, double t, double t_end, std::uint64_t steps) const {
    io::check_series(out, {&gauges, &probes, &bodies, &lines, &excluded, &awas}, t, t_end, steps);
    gauge_files.check(out, t, t_end, steps);
  }
  void flush() {
    for (std::ofstream* f : {&gauges, &probes, &bodies, &lines, &excluded, &awas}) f->flush();
    gauge_files.flush();
  }
};

}  // namespace

RunResult run_case(const Case& c, const RunOptions& o, Backend& b) {
  using clock = std::chrono::steady_clock;
  RunResult res;
  io::check_output_folder(o.out);
  const bool two_d = c.two_d;
  const Series se = make_series(c, o);
  b.set_gauges(se.all());
  const double t_end = o.t_max >= 0.0 ? o.t_max : c.parameters.time_max;
  const double t_out = c.parameters.time_out;
  if (!(t_out > 0.0)) throw std::invalid_argument("parameter TimeOut: must be > 0");

  fs::create_directories(o.out);
  // Active absorption (awas.hpp): its control times bound the batches of steps.
  AwasController awas(c);
  for (const std::string& n : awas.describe()) res.notes.push_back(n);
  // <savedt>: every step's dt and its terms into DtInfo.csv (and DtAllInfo.csv).
  std::optional<io::SaveDtWriter> save_dt;
  if (c.save_dt) {
    save_dt.emplace(o.out, *c.save_dt, t_out, o.resume);
    b.record_steps(true);
  }
  io::SaveDtWriter* sd = save_dt ? &*save_dt : nullptr;
  Schedule sch;
  if (o.resume) sch = read_checkpoint_file(o.out, b, awas, sd);
  Outputs out(o.out, se, b, awas, o.resume, b.time());
  io::PvdCollection pvd(o.out / "snapshots.pvd", o.resume, sch.snapshot);
  const FloatingBodies& bodies = b.bodies();
  const bool with_bodies = !bodies.empty(), with_lines = bodies.moorings() != nullptr;
  const fs::path xfile = o.out / "excluded.csv";
  if (with_lines) {
    const auto& rel = bodies.relaxation();
    char note[160];
    std::snprintf(note, sizeof note,
                  "mooring lines' initial state: %s, largest node residual %.3g N",
                  rel.static_converged ? "static equilibrium" : "static solve NOT converged",
                  rel.static_residual);
    res.notes.emplace_back(note);
    if (rel.ran && !rel.converged)
      res.warnings.push_back(
          "the mooring lines' dynamic relaxation did not converge within tmaxIC");
  }
  // <savevtk_moorings>: the lines at every output time, OUT/moorings/moorings_NNNN.vtp (NNNN the
  // output's number, as the particle snapshots'), listed in OUT/moorings.pvd with their times.
  const bool vtk_lines = with_lines && bodies.moorings()->config().output.vtk_lines;
  std::optional<io::PvdCollection> lines_pvd;
  if (vtk_lines) {
    std::filesystem::create_directories(o.out / "moorings");
    lines_pvd.emplace(o.out / "moorings.pvd", o.resume, sch.snapshot, "moorings");
  }
  // Excluded particles after every batch, flushed at once: they are few, and a run that stops
  // or is killed then keeps every one it excluded.
  auto record_excluded = [&] {
    const auto rows = b.take_excluded();
    if (rows.empty()) return;
    io::write_excluded_rows(out.excluded, rows);
    out.excluded.flush();
  };
  // The time of the last row written (MinFluidStop adds one); a resumed run has its rows up to
  // the checkpoint.
  double last_row_t = o.resume ? b.time() : -1.0;
  // The row of an output time: the gauges' values and interval peaks, the bodies, the
  // lines' tensions; then new intervals, the snapshot, the next output time.
  auto write_row = [&] {
    const double t = b.time();
    last_row_t = t;
    const std::vector<GaugeReading> r = b.readings();
    out.gauges << t;
    for (std::size_t g = 0; g < se.elevation.size(); ++g)
      out.gauges << ',' << r[g].value[2] << ',' << r[g].peak;
    out.gauges << '\n';
    out.probes << t;
    for (std::size_t p = 0; p < se.probes.size(); ++p) {
      const GaugeReading& q = r[se.elevation.size() + p];
      out.probes << ',' << q.value[0];
      if (!two_d) out.probes << ',' << q.value[1];
      out.probes << ',' << q.value[2] << ',' << q.peak;
    }
    out.probes << '\n';
    if (with_bodies) io::write_bodies_row(out.bodies, t, b.bodies());
    if (with_lines) {
      mooring::write_tensions_row(out.lines, t, *b.bodies().moorings());
      if (vtk_lines) {
        const std::string name = fmt::format("moorings_{:04d}.vtp", sch.snapshot);
        mooring::write_lines_vtp(o.out / "moorings" / name, t, *b.bodies().moorings());
        lines_pvd->add(sch.snapshot, t, "moorings/" + name);
      }
      b.reset_mooring_peaks();
    }
    b.reset_peaks();
    if (o.snapshots) write_snapshot(o.out, b, sch.snapshot, pvd);
    ++sch.snapshot;
    ++res.outputs;
    // The next output time: the first multiple of TimeOut after t, or of the <timeout> table
    // (as JDsOutputTime).
    sch.next_out = next_output_time(c.parameters, t);
  };
  auto control = [&] {
    awas.update(b);
    awas.write_row(out.awas);
  };
  if (!o.resume) {
    b.measure_gauges();
    out.gauge_files.measure(b);  // force and mesh gauges on their own schedule
    write_row();
    if (!awas.empty()) control();
  }
  auto checkpoint = [&] {
    out.flush();
    if (sd) sd->flush();
    write_checkpoint_file(o.out, b, sch, awas, sd);
  };
  // The series streams, savedt's too: a failed write is reported where it happened.
  auto check = [&](double t, std::uint64_t steps) {
    out.check(o.out, t, t_end, steps);
    if (sd) io::check_series(o.out, {&sd->info_stream(), &sd->all_stream()}, t, t_end, steps);
  };
  // Which CPU or GPU runs it (a pool of runs shares the GPUs of a machine, one run each).
  const std::string device = b.device_name();
  io::write_run_status(o.out, "running", b.time(), t_end, b.diagnostics().steps, "", device);

  const auto start = clock::now();
  auto last_ck = start, last_prog = start;
  std::uint64_t steps_at_prog = b.diagnostics().steps;
  double t_at_prog = b.time();
  const std::uint64_t batch = std::max<std::uint64_t>(1, b.batch_steps());
  // MinFluidStop (numerical_faults.hpp): the fewest fluid particles the run goes on with.
  const std::uint64_t min_fluid =
      min_fluid_count(c.parameters.min_fluid_stop, b.diagnostics().initial_fluid);
  std::string min_fluid_stop;  // the reason, once it stopped the run
  try {
    while (b.time() < t_end - 1e-12) {
      b.advance(batch, std::min({sch.next_out, t_end, awas.next_time(),
                                 out.gauge_files.next_time(b.time())}));
      record_excluded();
      if (sd) sd->add(b.take_step_records());
      const double t = b.time();
      out.gauge_files.measure(b);
      const bool row = t >= sch.next_out - 1e-12;
      if (row) write_row();
      if (t >= awas.next_time() - 1e-12) control();
      const Diagnostics d = b.diagnostics();
      if (min_fluid_reached(d.excluded(), d.initial_fluid, min_fluid)) {
        // MinFluidStop: the run ends here, its outputs written at this time (DualSPHysics
        // saves a part and sets TimeMax to the time reached).
        if (!row && t > last_row_t) write_row();  // a resumed run that stops at once: none
        min_fluid_stop = fmt::format(
            "MinFluidStop {}: {} fluid particles left, fewer than {} ({} of the initial {}): the "
            "run ended at t = {} s, step {}, before TimeMax; outputs written up to that time",
            c.parameters.min_fluid_stop, d.initial_fluid - d.excluded(), min_fluid,
            c.parameters.min_fluid_stop, d.initial_fluid, num(t), d.steps);
        check(t, d.steps);
        break;
      }
      check(t, d.steps);
      if (const int sig = stop_requested()) {
        checkpoint();
        const std::string why = "stopped by signal " + std::to_string(sig) + " at t = " + num(t) +
                                " s, step " + std::to_string(d.steps) +
                                "; outputs and checkpoint written in " + o.out.string() +
                                " (the run resumes from them)";
        io::write_run_status(o.out, "interrupted", t, t_end, d.steps, why, device);
        throw RunInterrupted(why, sig);
      }
      const auto now = clock::now();
      if (o.checkpoint_minutes > 0.0 &&
          std::chrono::duration<double>(now - last_ck).count() >= 60.0 * o.checkpoint_minutes) {
        checkpoint();
        // How far the run got, for whoever looks while it runs or after a hard kill.
        io::write_run_status(o.out, "running", t, t_end, d.steps, "", device);
        last_ck = now;
      }
      const double since = std::chrono::duration<double>(now - last_prog).count();
      if (o.on_progress && since >= o.progress_seconds) {
        RunProgress p;
        p.t = t;
        p.t_end = t_end;
        p.steps = d.steps;
        p.steps_per_second = double(d.steps - steps_at_prog) / since;
        const double rate = (t - t_at_prog) / since;  // sim s per wall s
        p.eta_seconds = rate > 0.0 ? (t_end - t) / rate : 0.0;
        p.particles = std::size_t(c.particles.size() - d.excluded());
        p.excluded = d.excluded();
        o.on_progress(p);
        last_prog = now;
        steps_at_prog = d.steps;
        t_at_prog = t;
      }
    }
  } catch (const SimulationError& e) {
    record_excluded();  // a PartsOutMax stop: the step's exclusions, the last one named
    if (sd) {           // up to the failed step, its interval's row too
      sd->add(b.take_step_records());
      sd->finish();
    }
    const double t = b.time();
    std::string why = e.what();
    if (b.stopped_on_nan()) {
      out.flush();
      why += "; outputs up to t = " + num(t) + " s written; the last checkpoint (if any) is " +
             (o.out / "checkpoint.bin").string() + " (none is written of a non-finite state)";
    } else {  // the state of the last complete step
      checkpoint();
      why += "; outputs written, last checkpoint " + (o.out / "checkpoint.bin").string() +
             " at t = " + num(t) + " s";
    }
    io::write_run_status(o.out, "failed", t, t_end, b.diagnostics().steps, why, device);
    throw SimulationError(why);
  }
  if (sd) sd->finish();  // the last interval's row
  checkpoint();
  const Diagnostics d = b.diagnostics();
  // The last rows reach the files only at this flush: a full disk shows here, not "completed".
  check(b.time(), d.steps);
  io::write_run_status(o.out, "completed", b.time(), t_end, d.steps, min_fluid_stop, device);
  if (!min_fluid_stop.empty()) res.warnings.push_back(min_fluid_stop);
  res.t_end = b.time();
  res.steps = d.steps;
  res.wall_seconds = std::chrono::duration<double>(clock::now() - start).count();
  res.particles = std::size_t(c.particles.size() - d.excluded());
  res.diagnostics = d;
  if (with_lines)
    for (const std::string& w : bodies.moorings()->warnings()) res.warnings.push_back(w);
  if (d.dt_min_hits > 0)
    res.warnings.push_back(std::to_string(d.dt_min_hits) + " steps had their dt raised to DtMin");
  if (d.excluded() > 0)
    res.warnings.push_back(std::to_string(d.excluded()) +
                           " fluid particles were excluded (each in " + xfile.string() + ")");
  return res;
}

RunResult run_case(const Case& c, const RunOptions& o) {
  io::check_output_folder(o.out);  // before the set-up, which can take long
  BackendOptions bo;
  bo.device = o.device;
  bo.threads = o.threads;
  const std::unique_ptr<Backend> b = make_backend(c, bo);
  return run_case(c, o, *b);
}

}  // namespace wavetank::solver
