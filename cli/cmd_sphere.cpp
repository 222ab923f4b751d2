// `wavetank sphere`: heave of a freely floating sphere (draft, hydrostatic stiffness,
// Hulme's (1982) frequency-dependent added mass and radiation damping, natural and damped
// period solved self-consistently). The theory is wavetheory/sphere.hpp.
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "commands.hpp"
#include "output.hpp"
#include "wavetank/analysis/decay.hpp"
#include "wavetank/wavetheory/sphere.hpp"

namespace wavetank::cli {

namespace wt = wavetank::wavetheory;

namespace {
struct SphereOptions {
  double radius = 0.0;
  double mass = 0.0;
  double rho = wt::kRhoWater;
  double gravity = wt::kGravity;
  std::optional<double> release;
  double t_max = 1.0;
  double sample = 0.005;
  std::string csv;
  bool json = false;
};

void run_sphere(const SphereOptions& o) {
  if (!(o.radius > 0.0))
    throw UsageError(fmt::format("--radius must be positive, got {}", o.radius));
  if (!(o.mass > 0.0)) throw UsageError(fmt::format("--mass must be positive, got {}", o.mass));
  if (!(o.rho > 0.0)) throw UsageError(fmt::format("--rho must be positive, got {}", o.rho));
  if (!(o.gravity > 0.0))
    throw UsageError(fmt::format("--gravity must be positive, got {}", o.gravity));
  wt::FloatingSphere f;
  try {
    f = wt::floating_sphere_heave(o.radius, o.mass, o.rho, o.gravity);
  } catch (const std::domain_error& e) {
    throw UsageError(e.what());  // e.g. a mass that sinks the sphere
  }
  // The release: the large-amplitude model sampled every --sample s and analysed as a record.
  std::optional<wavetank::analysis::SphereReleaseDecay> rel;
  if (o.release) {
    if (!std::isfinite(*o.release) || std::abs(*o.release) >= f.draft)
      throw UsageError(fmt::format(
          "--release {} m: expected a height above equilibrium smaller than the draft {:.5f} m",
          *o.release, f.draft));
    if (!(o.t_max > 0.0)) throw UsageError(fmt::format("--tmax must be positive, got {}", o.t_max));
    if (!(o.sample > 0.0) || o.sample * 16 > o.t_max)
      throw UsageError(fmt::format(
          "--sample {} s: expected a positive interval with at least 16 samples in --tmax {} s",
          o.sample, o.t_max));
    std::vector<double> t;
    for (std::size_t k = 0; double(k) * o.sample <= o.t_max + 1e-12; ++k)
      t.push_back(double(k) * o.sample);
    wavetank::analysis::DecayOptions d;
    d.mass = f.mass;
    d.added_mass = f.added_mass;
    try {
      rel = wavetank::analysis::analyse_sphere_release(f, *o.release, t, d);
    } catch (const std::invalid_argument& e) {
      throw UsageError(
          fmt::format("--release {} m over --tmax {} s: {}", *o.release, o.t_max, e.what()));
    }
    if (!o.csv.empty()) {
      auto out = open_csv(o.csv);
      out << "t [s],z above equilibrium [m]\n";
      for (std::size_t i = 0; i < t.size(); ++i) out << t[i] << ',' << rel->series.x[i] << '\n';
    }
  }
  if (o.json) {
    nlohmann::json rj;
    if (rel)
      rj = {{"release", *o.release},
            {"t_max", o.t_max},
            {"damped_period", rel->decay.damped_period},
            {"damping_ratio", rel->decay.damping_ratio},
            {"natural_period", rel->decay.natural_period},
            {"extrema", rel->decay.extrema.size()}};
    print_json({{"radius", f.radius},
                {"mass", f.mass},
                {"rho", f.rho},
                {"gravity", f.gravity},
                {"draft", f.draft},
                {"submerged_volume", f.submerged_volume},
                {"waterplane_area", f.waterplane_area},
                {"stiffness", f.stiffness},
                {"added_mass", f.added_mass},
                {"added_mass_low_freq", f.added_mass_low_freq},
                {"added_mass_high_freq", f.added_mass_high_freq},
                {"radiation_damping", f.radiation_damping},
                {"damping_ratio", f.damping_ratio},
                {"natural_frequency", f.natural_frequency},
                {"natural_period", f.natural_period},
                {"kr", f.kr},
                {"damped_frequency", f.damped_frequency},
                {"damped_period", f.damped_period},
                {"release_model", rj},
                {"warnings", f.warnings}},
               {{"radius", "m"},
                {"mass", "kg"},
                {"rho", "kg/m^3"},
                {"gravity", "m/s^2"},
                {"draft", "m"},
                {"submerged_volume", "m^3"},
                {"waterplane_area", "m^2"},
                {"stiffness", "N/m"},
                {"added_mass", "kg"},
                {"added_mass_low_freq", "kg"},
                {"added_mass_high_freq", "kg"},
                {"radiation_damping", "kg/s"},
                {"damping_ratio", "1"},
                {"natural_frequency", "rad/s"},
                {"natural_period", "s"},
                {"kr", "1"},
                {"damped_frequency", "rad/s"},
                {"damped_period", "s"},
                {"release", "m"},
                {"t_max", "s"},
                {"extrema", "1"}});
    return;
  }
  for (const std::string& w : f.warnings) warn(w);
  fmt::print("Floating sphere in heave (R = {} m, M = {} kg, rho = {} kg/m^3)\n", f.radius, f.mass,
             f.rho);
  fmt::print("  draft s                 {:12.6f} m     (s/R = {:.4f})\n", f.draft,
             f.draft / f.radius);
  fmt::print("  waterplane area         {:12.6e} m^2\n", f.waterplane_area);
  fmt::print("  hydrostatic stiffness C {:12.5f} N/m\n", f.stiffness);
  fmt::print(
      "  added mass a(w_n)       {:12.6f} kg    (limits {:.6f} at w -> 0, {:.6f} at "
      "w -> inf)\n",
      f.added_mass, f.added_mass_low_freq, f.added_mass_high_freq);
  fmt::print("  radiation damping b     {:12.6f} kg/s\n", f.radiation_damping);
  fmt::print("  damping ratio zeta      {:12.5f}       (b / (2 (M + a) w_n))\n", f.damping_ratio);
  fmt::print("  natural frequency w_n   {:12.5f} rad/s (K R = {:.4f})\n", f.natural_frequency,
             f.kr);
  fmt::print("  natural period T_n      {:12.5f} s\n", f.natural_period);
  fmt::print("  damped period T_d       {:12.5f} s\n", f.damped_period);
  if (rel)
    fmt::print(
        "  released {} m above equilibrium (the cap's force; a, b at w_n), analysed over "
        "{} s:\n    T_d {:.5f} s, zeta {:.4f}, {} extrema\n",
        *o.release, o.t_max, rel->decay.damped_period, rel->decay.damping_ratio,
        rel->decay.extrema.size());
}
}  // namespace

void add_sphere(CLI::App& app) {
  auto opts = std::make_shared<SphereOptions>();
  CLI::App* sub = app.add_subcommand(
      "sphere", "Heave of a floating sphere: draft, stiffness, added mass, natural period");
  sub->add_option("--radius", opts->radius, "Sphere radius R [m]")->required();
  sub->add_option("--mass", opts->mass, "Sphere mass M [kg]")->required();
  sub->add_option("--rho", opts->rho, "Water density [kg/m^3] (default 1000)");
  sub->add_option("--gravity", opts->gravity, "Gravity g [m/s^2] (default 9.81)");
  auto* rel =
      sub->add_option("--release", opts->release,
                      "Release height above equilibrium [m]: integrate the large-amplitude model "
                      "(the spherical cap's hydrostatic force) and analyse it as a decay record");
  sub->add_option("--tmax", opts->t_max, "With --release: duration [s] (default 1)")->needs(rel);
  sub->add_option("--sample", opts->sample,
                  "With --release: sampling interval of the analysed series [s] (default 0.005)")
      ->needs(rel);
  sub->add_option("--csv", opts->csv, "With --release: write the series (t [s], z [m]) here")
      ->needs(rel);
  sub->add_flag("--json", opts->json, "Print one JSON object (SI units)");
  sub->footer(
      "Example:\n"
      "  wavetank sphere --radius 0.030795 --mass 0.06078          # the nanoCIEM buoy\n"
      "  wavetank sphere --radius 0.030795 --mass 0.06078 --json\n"
      "  wavetank sphere --radius 0.0308 --mass 0.06078 --release 0.02 --csv release.csv\n");
  sub->callback([opts] { run_sphere(*opts); });
}

}  // namespace wavetank::cli
