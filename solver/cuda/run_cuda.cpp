// run_case_cuda (cuda_backend.hpp): the time loop of run.cpp on the CUDA backend. The steps
// between two output times run on the device without a host read (CudaSimulation::advance
// stops after the first step that reaches the output time); the gauges and probes are
// measured on the device after every step (for the interval peaks) and read at output
// times; snapshots copy the state back; floating bodies are read at output times into
// bodies.csv (io/body_series.hpp), their mooring lines' end tensions into mooring.csv. The
// outputs have run.cpp's names and columns.
// Checkpoints (CudaSimulation::save, the CUDA backend's own format) are written right after
// an output row, once `checkpoint_minutes` of wall time have passed and at the end, so that
// the gauge peaks (not saved) restart as they do after any row; --resume drops the CSV rows
// written after the checkpoint's time and continues. Excluded particles go to excluded.csv
// after every batch of steps (the device records them; io/excluded_series.hpp, as run.cpp).
// A PartsOutMax or dt-collapse stop leaves the state of the complete step that caused it
// and writes a checkpoint of it, as on the CPU; a non-finite state writes none (the device
// state is then the failed step's); the last one stays. SIGINT and SIGTERM stop the run
// after the batch in flight with a checkpoint and the outputs so far; run_status.json says
// how the run stands (io/run_files.hpp), as on the CPU.
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "wavetank/solver/cuda_backend.hpp"
#include "wavetank/solver/io/body_series.hpp"
#include "wavetank/solver/io/excluded_series.hpp"
#include "wavetank/solver/io/run_files.hpp"
#include "wavetank/solver/io/vtu_writer.hpp"
#include "wavetank/solver/mooring/mooring_system.hpp"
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

/// The point of a column name, "x=1.035 z=-0.05": space-separated, since a comma inside an
/// unquoted CSV header name splits the column (the analysis readers then refuse the file).
std::string where(const Vec3& p, bool two_d, bool with_z) {
  std::string s = "x=" + num(p[0]);
  if (!two_d) s += " y=" + num(p[1]);
  if (with_z) s += " z=" + num(p[2]);
  return s;
}

void write_snapshot(const fs::path& out, const CudaSimulation& sim, std::uint64_t index) {
  const ParticleState s = sim.state();
  const std::size_t n = s.size();
  std::vector<Vec3> pos(n), vel(n);
  std::vector<double> press(n);
  std::vector<std::uint8_t> kind(n);
  const auto& k = sim.case_def().constants;
  const physics::TaitEos<double> eos(k.rho0, k.c0, k.gamma);
  for (std::size_t i = 0; i < n; ++i) {
    pos[i] = {s.x[i], s.y[i], s.z[i]};
    vel[i] = {s.vx[i], s.vy[i], s.vz[i]};
    press[i] = eos.pressure(s.rho[i]);
    kind[i] = std::uint8_t(s.kind[i]);
  }
  char name[32];
  std::snprintf(name, sizeof name, "part_%04llu.vtu", static_cast<unsigned long long>(index));
  io::write_vtu(out / "snapshots" / name, pos,
                {{"density", std::span<const double>(s.rho)},
                 {"pressure", std::span<const double>(press)},
                 {"kind", std::span<const std::uint8_t>(kind)},
                 {"mk", std::span<const std::uint32_t>(s.mk)},
                 {"id", std::span<const std::uint32_t>(s.id)}},
                {{"velocity", vel}});
}

constexpr char kRunMagic[8] = {'W', 'T', 'G', 'R', 'U', 'N', 'C', '1'};

void write_checkpoint(const fs::path& out, const CudaSimulation& sim, std::uint64_t snapshot) {
  const fs::path tmp = out / "checkpoint.bin.tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("checkpoint: cannot write " + tmp.string());
    sim.save(f);
    f.write(kRunMagic, sizeof kRunMagic);
    f.write(reinterpret_cast<const char*>(&snapshot), sizeof snapshot);
    if (!f) throw std::runtime_error("checkpoint: write failed: " + tmp.string());
  }
  fs::rename(tmp, out / "checkpoint.bin");
}

std::uint64_t read_checkpoint(const fs::path& out, CudaSimulation& sim) {
  const fs::path file = out / "checkpoint.bin";
  std::ifstream f(file, std::ios::binary);
  if (!f) throw std::runtime_error("--resume: no checkpoint at " + file.string());
  try {
    sim.load(f);
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
  char magic[8];
  std::uint64_t snapshot = 0;
  f.read(magic, sizeof magic);
  f.read(reinterpret_cast<char*>(&snapshot), sizeof snapshot);
  if (!f || std::memcmp(magic, kRunMagic, sizeof magic) != 0)
    throw std::runtime_error(file.string() + ": the run block of the checkpoint is missing");
  return snapshot;
}

}  // namespace

RunResult run_case_cuda(const Case& c, const RunOptions& o, const CudaOptions& co) {
  using clock = std::chrono::steady_clock;
  RunResult res;
  io::check_output_folder(o.out);  // before the set-up, as run.cpp
  CudaSimulation sim(c, co);
  const bool two_d = c.two_d;
  std::vector<Gauge> elevation, probes;
  for (const Gauge& g : c.gauges)
    (g.type == Gauge::Type::velocity ? probes : elevation).push_back(g);
  for (const Vec3& p : o.extra_gauges) {  // as run.cpp: a vertical line through the domain
    Gauge g;
    g.type = Gauge::Type::swl;
    double zlo = c.parameters.domain_min[2], zhi = c.parameters.domain_max[2];
    if (zlo == zhi) {
      zlo = c.point_min[2];
      zhi = c.point_max[2];
    }
    if (zlo == zhi) {
      zlo = 1e300;
      zhi = -1e300;
      for (const auto& q : c.particles.position) {
        zlo = std::min(zlo, q[2]);
        zhi = std::max(zhi, q[2]);
      }
    }
    g.point0 = {p[0], two_d ? 0.0 : p[1], zlo};
    g.point2 = {p[0], two_d ? 0.0 : p[1], zhi};
    g.dp_search = 0.5 * c.dp;
    elevation.push_back(g);
  }
  for (const Vec3& p : o.extra_probes) {
    Gauge g;
    g.type = Gauge::Type::velocity;
    g.point0 = p;
    probes.push_back(g);
  }
  std::vector<Gauge> all = elevation;
  all.insert(all.end(), probes.begin(), probes.end());
  sim.set_gauges(all);

  fs::create_directories(o.out);
  std::uint64_t snapshot = 0;
  const bool with_bodies = !sim.bodies().empty();
  const fs::path xfile = o.out / "excluded.csv";
  if (o.resume) {
    snapshot = read_checkpoint(o.out, sim);
    const double t_ck = sim.time();
    io::truncate_rows_after(o.out / "gauges.csv", t_ck);
    io::truncate_rows_after(o.out / "probes.csv", t_ck);
    if (with_bodies) io::truncate_rows_after(o.out / "bodies.csv", t_ck);
  }
  std::ofstream xout = io::open_excluded_log(o.out, o.resume, sim.time());
  // After every batch (CudaSimulation::advance), flushed at once: they are few, and a run
  // that stops or is killed keeps every one it excluded.
  auto record_excluded = [&] {
    const auto rows = sim.take_excluded();
    if (rows.empty()) return;
    io::write_excluded_rows(xout, rows);
    xout.flush();
  };
  const auto mode = o.resume ? std::ios::app : std::ios::trunc;
  std::ofstream gout(o.out / "gauges.csv", mode), pout(o.out / "probes.csv", mode);
  if (!gout || !pout) throw std::runtime_error("run: cannot write in " + o.out.string());
  gout.precision(9);
  pout.precision(9);
  std::ofstream bout;
  if (with_bodies) {
    bout.open(o.out / "bodies.csv", mode);
    if (!bout) throw std::runtime_error("run: cannot write " + (o.out / "bodies.csv").string());
    bout.precision(9);
    if (!o.resume) bout << io::bodies_header(sim.bodies()) << '\n';
  }
  // Mooring lines: mooring.csv as run.cpp writes it (end tensions and their peaks within each
  // output interval, from the host's lines, which the device's steps advance).
  const mooring::MooringSystem* lines = sim.bodies().moorings();
  std::ofstream mout;
  if (lines) {
    const fs::path mfile = o.out / "mooring.csv";
    if (o.resume) io::truncate_rows_after(mfile, sim.time());
    mout.open(mfile, mode);
    if (!mout) throw std::runtime_error("run: cannot write " + mfile.string());
    mout.precision(9);
    if (!o.resume) mout << io::tensions_header(*lines) << '\n';
    const auto& rel = sim.bodies().relaxation();
    if (rel.ran && !rel.converged)
      res.warnings.push_back(
          "the mooring lines' dynamic relaxation did not converge within tmaxIC");
  }
  std::ostringstream gh, ph;  // headers (written only to a new run's files)
  gh << "t [s]";
  for (const Gauge& g : elevation) {
    const std::string w = where(g.point0, two_d, false);
    const std::string q = g.type == Gauge::Type::maxz ? "zmax" : "eta";
    gh << "," << q << "(" << w << ") [m]," << q << "_peak(" << w << ") [m]";
  }
  gh << '\n';
  ph << "t [s]";
  for (const Gauge& g : probes) {
    const std::string w = where(g.point0, two_d, true);
    ph << ",u(" << w << ") [m/s]";
    if (!two_d) ph << ",v(" << w << ") [m/s]";
    ph << ",w(" << w << ") [m/s],speed_peak(" << w << ") [m/s]";
  }
  ph << '\n';

  if (!o.resume) {
    gout << gh.str();
    pout << ph.str();
  }
  const double t_end = o.t_max >= 0.0 ? o.t_max : c.parameters.time_max;
  const double t_out = c.parameters.time_out;
  if (!(t_out > 0.0)) throw std::invalid_argument("parameter TimeOut: must be > 0");
  auto write_row = [&](double t) {
    const auto r = sim.readings();
    gout << t;
    for (std::size_t g = 0; g < elevation.size(); ++g)
      gout << ',' << r[g].value[2] << ',' << r[g].peak;
    gout << '\n';
    pout << t;
    for (std::size_t p = 0; p < probes.size(); ++p) {
      const auto& q = r[elevation.size() + p];
      pout << ',' << q.value[0];
      if (!two_d) pout << ',' << q.value[1];
      pout << ',' << q.value[2] << ',' << q.peak;
    }
    pout << '\n';
    if (with_bodies) io::write_bodies_row(bout, t, sim.bodies());
    if (lines) {
      io::write_tensions_row(mout, t, *sim.bodies().moorings());
      mout.flush();
      sim.reset_mooring_peaks();
    }
    sim.reset_peaks();
    if (o.snapshots) write_snapshot(o.out, sim, snapshot);
    ++snapshot;
    ++res.outputs;
  };
  if (o.resume) {
    sim.reset_peaks();
  } else {
    sim.measure_gauges();
    write_row(sim.time());
  }

  const auto start = clock::now();
  auto last_prog = start, last_ck = start;
  double t = sim.time();
  std::uint64_t steps_at_prog = 0;
  double t_at_prog = t;
  io::write_run_status(o.out, "running", t, t_end, sim.diagnostics().steps, "");
  try {
    while (t < t_end - 1e-12) {
      const double next_out = (std::floor(t / t_out + 1e-9) + 1.0) * t_out;
      sim.advance(std::numeric_limits<std::uint64_t>::max(), std::min(next_out, t_end));
      record_excluded();
      t = sim.time();
      io::check_series(o.out, {&gout, &pout, &bout, &mout, &xout}, t, t_end,
                       sim.diagnostics().steps);
      const auto now = clock::now();
      if (t >= next_out - 1e-12) {
        write_row(t);
        if (o.checkpoint_minutes > 0.0 &&
            std::chrono::duration<double>(now - last_ck).count() >= 60.0 * o.checkpoint_minutes) {
          gout.flush();
          pout.flush();
          bout.flush();
          mout.flush();
          xout.flush();
          write_checkpoint(o.out, sim, snapshot);
          // How far the run got, for whoever looks while it runs or after a hard kill.
          io::write_run_status(o.out, "running", t, t_end, sim.diagnostics().steps, "");
          last_ck = now;
        }
      }
      // SIGINT/SIGTERM (stop.hpp): after the row of an output time that this batch reached, so
      // that the resumed run (which continues to the next output time) does not skip it.
      if (const int sig = stop_requested()) {
        gout.flush();
        pout.flush();
        bout.flush();
        write_checkpoint(o.out, sim, snapshot);
        const std::string why = "stopped by signal " + std::to_string(sig) + " at t = " + num(t) +
                                " s, step " + std::to_string(sim.diagnostics().steps) +
                                "; outputs and checkpoint written in " + o.out.string() +
                                ": continue with --resume " + o.out.string();
        io::write_run_status(o.out, "interrupted", t, t_end, sim.diagnostics().steps, why);
        throw RunInterrupted(why, sig);
      }
      const double since = std::chrono::duration<double>(now - last_prog).count();
      if (o.on_progress && since >= o.progress_seconds) {
        const Diagnostics d = sim.diagnostics();
        RunProgress p;
        p.t = t;
        p.t_end = t_end;
        p.steps = d.steps;
        p.steps_per_second = double(d.steps - steps_at_prog) / since;
        const double rate = (t - t_at_prog) / since;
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
    record_excluded();  // the stop's step: its exclusions, the last one named (PartsOutMax)
    gout.flush();
    pout.flush();
    bout.flush();
    t = sim.time();
    std::string why = e.what();
    if (sim.stopped_on_nan()) {
      why += "; outputs up to t = " + num(t) + " s written; the last checkpoint (if any) is " +
             (o.out / "checkpoint.bin").string() +
             " (none is written from a step that went non-finite on the CUDA backend)";
    } else {  // the state of the complete step that stopped it, as run.cpp
      write_checkpoint(o.out, sim, snapshot);
      why += "; outputs written, last checkpoint " + (o.out / "checkpoint.bin").string() +
             " at t = " + num(t) + " s";
    }
    io::write_run_status(o.out, "failed", t, t_end, sim.diagnostics().steps, why);
    throw SimulationError(why);
  }
  gout.flush();
  pout.flush();
  bout.flush();
  mout.flush();
  xout.flush();
  write_checkpoint(o.out, sim, snapshot);
  const Diagnostics d = sim.diagnostics();
  // The last rows reach the files only at the flush: a full disk shows here, not "completed".
  io::check_series(o.out, {&gout, &pout, &bout, &mout, &xout}, t, t_end, d.steps);
  io::write_run_status(o.out, "completed", t, t_end, d.steps, "");
  res.t_end = t;
  res.steps = d.steps;
  res.wall_seconds = std::chrono::duration<double>(clock::now() - start).count();
  res.particles = std::size_t(c.particles.size() - d.excluded());
  res.diagnostics = d;
  if (lines)
    for (const std::string& w : lines->warnings()) res.warnings.push_back(w);
  if (d.dt_min_hits > 0)
    res.warnings.push_back(std::to_string(d.dt_min_hits) + " steps had their dt raised to DtMin");
  if (d.excluded() > 0)
    res.warnings.push_back(std::to_string(d.excluded()) +
                           " fluid particles were excluded (each in " + xfile.string() + ")");
  return res;
}

}  // namespace wavetank::solver
