// The time loop of `wavetank run`: steps the simulation and writes series, snapshots and
// checkpoints on their schedules.
#include "wavetank/solver/run.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include "wavetank/solver/gauges.hpp"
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

struct Series {
  std::vector<Gauge> elevation;  ///< swl and maxz gauges
  std::vector<Vec3> probes;
  std::vector<double> eta_peak;    ///< per elevation gauge, max in the interval [m]
  std::vector<double> speed_peak;  ///< per probe [m/s]
};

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
  for (const Vec3& p : se.probes) {
    const std::string w = where(p, two_d, true);
    h += ",u(" + w + ") [m/s]";
    if (!two_d) h += ",v(" + w + ") [m/s]";
    h += ",w(" + w + ") [m/s],speed_peak(" + w + ") [m/s]";
  }
  return h;
}

double elevation(const Simulation& sim, const Gauge& g) {
  return g.type == Gauge::Type::maxz ? measure_maxz(sim, g) : measure_swl(sim, g)[2];
}

constexpr char kRunMagic[8] = {'W', 'T', 'R', 'U', 'N', 'C', 'K', '1'};

struct Schedule {
  double next_out = 0.0;
  std::uint64_t snapshot = 0;
};

void write_checkpoint(const fs::path& out, const Simulation& sim, const Schedule& sch,
                      const Series& se) {
  const fs::path tmp = out / "checkpoint.bin.tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("checkpoint: cannot write " + tmp.string());
    sim.save(f);
    f.write(kRunMagic, sizeof kRunMagic);
    f.write(reinterpret_cast<const char*>(&sch.next_out), sizeof sch.next_out);
    f.write(reinterpret_cast<const char*>(&sch.snapshot), sizeof sch.snapshot);
    const std::uint64_t ne = se.eta_peak.size(), npr = se.speed_peak.size();
    f.write(reinterpret_cast<const char*>(&ne), sizeof ne);
    f.write(reinterpret_cast<const char*>(se.eta_peak.data()), std::streamsize(ne * 8));
    f.write(reinterpret_cast<const char*>(&npr), sizeof npr);
    f.write(reinterpret_cast<const char*>(se.speed_peak.data()), std::streamsize(npr * 8));
    if (!f) throw std::runtime_error("checkpoint: write failed: " + tmp.string());
  }
  fs::rename(tmp, out / "checkpoint.bin");
}

void read_checkpoint(const fs::path& out, Simulation& sim, Schedule& sch, Series& se) {
  const fs::path file = out / "checkpoint.bin";
  std::ifstream f(file, std::ios::binary);
  if (!f) throw std::runtime_error("--resume: no checkpoint at " + file.string());
  try {
    sim.load(f);
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
  char magic[8];
  f.read(magic, sizeof magic);
  if (!f || std::memcmp(magic, kRunMagic, sizeof magic) != 0)
    throw std::runtime_error(file.string() + ": the run block of the checkpoint is missing");
  f.read(reinterpret_cast<char*>(&sch.next_out), sizeof sch.next_out);
  f.read(reinterpret_cast<char*>(&sch.snapshot), sizeof sch.snapshot);
  std::uint64_t ne = 0, npr = 0;
  f.read(reinterpret_cast<char*>(&ne), sizeof ne);
  if (ne != se.eta_peak.size())
    throw std::runtime_error(file.string() + ": written with another set of gauges");
  f.read(reinterpret_cast<char*>(se.eta_peak.data()), std::streamsize(ne * 8));
  f.read(reinterpret_cast<char*>(&npr), sizeof npr);
  if (npr != se.speed_peak.size())
    throw std::runtime_error(file.string() + ": written with another set of probes");
  f.read(reinterpret_cast<char*>(se.speed_peak.data()), std::streamsize(npr * 8));
  if (!f) throw std::runtime_error(file.string() + ": the run block is truncated");
}

void write_snapshot(const fs::path& out, const Simulation& sim, std::uint64_t index) {
  const ParticleState& s = sim.state();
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
  // Written under a temporary name and renamed: a snapshot cut short (signal, full disk) never
  // looks like a complete one.
  const fs::path file = out / "snapshots" / name, tmp = file.string() + ".tmp";
  io::write_vtu(tmp, pos,
                {{"density", std::span<const double>(s.rho)},
                 {"pressure", std::span<const double>(press)},
                 {"kind", std::span<const std::uint8_t>(kind)},
                 {"mk", std::span<const std::uint32_t>(s.mk)},
                 {"id", std::span<const std::uint32_t>(s.id)}},
                {{"velocity", vel}});
  fs::rename(tmp, file);
}

}  // namespace

RunResult run_case(const Case& c, const RunOptions& o) {
  using clock = std::chrono::steady_clock;
  RunResult res;
  io::check_output_folder(o.out);
  Simulation sim(c, SimulationOptions{o.threads});
  const bool two_d = c.two_d;
  Series se;
  for (const Gauge& g : c.gauges) {
    if (g.type == Gauge::Type::velocity)
      se.probes.push_back(g.point0);
    else
      se.elevation.push_back(g);
  }
  // Command-line gauges: a vertical line through the whole domain at (x, y).
  for (const Vec3& p : o.extra_gauges) {
    Gauge g;
    g.type = Gauge::Type::swl;
    g.name = "gauge_x" + num(p[0]);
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
    se.elevation.push_back(g);
  }
  for (const Vec3& p : o.extra_probes) se.probes.push_back(p);
  se.eta_peak.assign(se.elevation.size(), -1e300);
  se.speed_peak.assign(se.probes.size(), 0.0);

  fs::create_directories(o.out);
  const fs::path gfile = o.out / "gauges.csv", pfile = o.out / "probes.csv";
  const fs::path bfile = o.out / "bodies.csv", mfile = o.out / "mooring.csv";
  const fs::path xfile = o.out / "excluded.csv";
  const FloatingBodies& bodies = sim.bodies();
  const bool with_bodies = !bodies.empty(), with_lines = bodies.moorings() != nullptr;
  Schedule sch;
  if (o.resume) {
    read_checkpoint(o.out, sim, sch, se);
    io::truncate_rows_after(gfile, sim.time());
    io::truncate_rows_after(pfile, sim.time());
    if (with_bodies) io::truncate_rows_after(bfile, sim.time());
    if (with_lines) io::truncate_rows_after(mfile, sim.time());
  } else {
    std::ofstream(gfile, std::ios::trunc) << gauge_header(se, two_d) << '\n';
    std::ofstream(pfile, std::ios::trunc) << probe_header(se, two_d) << '\n';
    if (with_bodies) std::ofstream(bfile, std::ios::trunc) << io::bodies_header(bodies) << '\n';
    if (with_lines)
      std::ofstream(mfile, std::ios::trunc) << io::tensions_header(*bodies.moorings()) << '\n';
  }
  std::ofstream gout(gfile, std::ios::app), pout(pfile, std::ios::app);
  if (!gout || !pout) throw std::runtime_error("run: cannot write " + gfile.string());
  std::ofstream bout, mout;
  if (with_bodies) bout.open(bfile, std::ios::app);
  if (with_lines) mout.open(mfile, std::ios::app);
  if ((with_bodies && !bout) || (with_lines && !mout))
    throw std::runtime_error("run: cannot write " + bfile.string());
  // Rows up to the checkpoint are the particles it no longer holds: kept, as gauges.csv's.
  std::ofstream xout = io::open_excluded_log(o.out, o.resume, sim.time());
  // Excluded particles after every step, flushed at once: they are few, and a run that stops
  // or is killed then keeps every one it excluded.
  auto record_excluded = [&] {
    const auto rows = sim.take_excluded();
    if (rows.empty()) return;
    io::write_excluded_rows(xout, rows);
    xout.flush();
  };
  gout.precision(9);
  pout.precision(9);
  bout.precision(9);
  mout.precision(9);
  if (with_lines) {
    const auto& rel = bodies.relaxation();
    if (rel.ran && !rel.converged)
      res.warnings.push_back(
          "the mooring lines' dynamic relaxation did not converge within tmaxIC");
  }

  const double t_end = o.t_max >= 0.0 ? o.t_max : c.parameters.time_max;
  const double t_out = c.parameters.time_out;
  if (!(t_out > 0.0)) throw std::invalid_argument("parameter TimeOut: must be > 0");

  // Measures every step (for the interval peaks) and writes a row at each output time.
  auto measure = [&](bool write) {
    std::vector<double> eta(se.elevation.size());
    for (std::size_t g = 0; g < se.elevation.size(); ++g) {
      eta[g] = elevation(sim, se.elevation[g]);
      se.eta_peak[g] = std::max(se.eta_peak[g], eta[g]);
    }
    std::vector<Vec3> vel(se.probes.size());
    for (std::size_t p = 0; p < se.probes.size(); ++p) {
      vel[p] = measure_velocity(sim, se.probes[p]);
      const double sp =
          std::sqrt(vel[p][0] * vel[p][0] + vel[p][1] * vel[p][1] + vel[p][2] * vel[p][2]);
      se.speed_peak[p] = std::max(se.speed_peak[p], sp);
    }
    if (!write) return;
    gout << sim.time();
    for (std::size_t g = 0; g < eta.size(); ++g) gout << ',' << eta[g] << ',' << se.eta_peak[g];
    gout << '\n';
    pout << sim.time();
    for (std::size_t p = 0; p < vel.size(); ++p) {
      pout << ',' << vel[p][0];
      if (!two_d) pout << ',' << vel[p][1];
      pout << ',' << vel[p][2] << ',' << se.speed_peak[p];
    }
    pout << '\n';
    if (with_bodies) io::write_bodies_row(bout, sim.time(), bodies);
    if (with_lines) {
      io::write_tensions_row(mout, sim.time(), *bodies.moorings());
      sim.bodies().moorings()->reset_peaks();
    }
    std::fill(se.eta_peak.begin(), se.eta_peak.end(), -1e300);
    std::fill(se.speed_peak.begin(), se.speed_peak.end(), 0.0);
    if (o.snapshots) write_snapshot(o.out, sim, sch.snapshot);
    ++sch.snapshot;
    ++res.outputs;
    // The next output time: the first multiple of TimeOut after t (as JDsOutputTime).
    const double k = std::floor(sim.time() / t_out + 1e-9);
    sch.next_out = (k + 1.0) * t_out;
  };
  if (!o.resume) measure(true);
  io::write_run_status(o.out, "running", sim.time(), t_end, sim.diagnostics().steps, "");

  const auto start = clock::now();
  auto last_ck = start, last_prog = start;
  std::uint64_t steps_at_prog = sim.diagnostics().steps;
  double t_at_prog = sim.time();
  auto checkpoint = [&] {
    gout.flush();
    pout.flush();
    bout.flush();
    mout.flush();
    write_checkpoint(o.out, sim, sch, se);
  };
  try {
    while (sim.time() < t_end - 1e-12) {
      sim.step();
      record_excluded();
      measure(sim.time() >= sch.next_out - 1e-12);
      io::check_series(o.out, {&gout, &pout, &bout, &mout, &xout}, sim.time(), t_end,
                       sim.diagnostics().steps);
      if (const int sig = stop_requested()) {
        checkpoint();
        const std::string why = "stopped by signal " + std::to_string(sig) +
                                " at t = " + num(sim.time()) + " s, step " +
                                std::to_string(sim.diagnostics().steps) +
                                "; outputs and checkpoint written in " + o.out.string() +
                                ": continue with --resume " + o.out.string();
        io::write_run_status(o.out, "interrupted", sim.time(), t_end, sim.diagnostics().steps, why);
        throw RunInterrupted(why, sig);
      }
      const auto now = clock::now();
      if (o.checkpoint_minutes > 0.0 &&
          std::chrono::duration<double>(now - last_ck).count() >= 60.0 * o.checkpoint_minutes) {
        checkpoint();
        // How far the run got, for whoever looks while it runs or after a hard kill.
        io::write_run_status(o.out, "running", sim.time(), t_end, sim.diagnostics().steps, "");
        last_ck = now;
      }
      const double since = std::chrono::duration<double>(now - last_prog).count();
      if (o.on_progress && since >= o.progress_seconds) {
        RunProgress p;
        p.t = sim.time();
        p.t_end = t_end;
        p.steps = sim.diagnostics().steps;
        p.steps_per_second = double(p.steps - steps_at_prog) / since;
        const double rate = (sim.time() - t_at_prog) / since;  // sim s per wall s
        p.eta_seconds = rate > 0.0 ? (t_end - sim.time()) / rate : 0.0;
        p.particles = sim.state().size();
        p.excluded = sim.diagnostics().excluded();
        o.on_progress(p);
        last_prog = now;
        steps_at_prog = p.steps;
        t_at_prog = sim.time();
      }
    }
  } catch (const SimulationError& e) {
    record_excluded();  // a PartsOutMax stop: the step's exclusions, the last one named
    checkpoint();
    const std::string why = std::string(e.what()) + "; outputs written, last checkpoint " +
                            (o.out / "checkpoint.bin").string() + " at t = " + num(sim.time()) +
                            " s";
    io::write_run_status(o.out, "failed", sim.time(), t_end, sim.diagnostics().steps, why);
    throw SimulationError(why);
  }
  checkpoint();
  // The last rows reach the files only at this flush: a full disk shows here, not "completed".
  xout.flush();
  io::check_series(o.out, {&gout, &pout, &bout, &mout, &xout}, sim.time(), t_end,
                   sim.diagnostics().steps);
  io::write_run_status(o.out, "completed", sim.time(), t_end, sim.diagnostics().steps, "");
  res.t_end = sim.time();
  res.steps = sim.diagnostics().steps;
  res.wall_seconds = std::chrono::duration<double>(clock::now() - start).count();
  res.particles = sim.state().size();
  res.diagnostics = sim.diagnostics();
  if (with_lines)
    for (const std::string& w : bodies.moorings()->warnings()) res.warnings.push_back(w);
  if (res.diagnostics.dt_min_hits > 0)
    res.warnings.push_back(std::to_string(res.diagnostics.dt_min_hits) +
                           " steps had their dt raised to DtMin");
  if (res.diagnostics.excluded() > 0)
    res.warnings.push_back(std::to_string(res.diagnostics.excluded()) +
                           " fluid particles were excluded (each in " + xfile.string() + ")");
  return res;
}

}  // namespace wavetank::solver
