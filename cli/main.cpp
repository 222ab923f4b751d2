// wavetank: the command-line entry point. Registers the subcommands and turns every error
// into a message on stderr and a non-zero exit (2: usage, 1: input or run failure).
#include <cstdio>
#include <exception>
#include <string>

#include <fmt/core.h>

#include "commands.hpp"
#include "output.hpp"
#include "parse_errors.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "wavetank: wave theory, SPH wave flume, buoy tracking and analysis for wave-flume "
      "laboratories"};
  app.set_version_flag("--version", std::string("wavetank ") + WAVETANK_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);

  wavetank::cli::add_wave(app);
  wavetank::cli::add_mooring(app);
  wavetank::cli::add_case(app);
  wavetank::cli::add_run(app);
  wavetank::cli::add_bench(app);
  wavetank::cli::add_sphere(app);
  wavetank::cli::add_reflection(app);
  wavetank::cli::add_decay(app);
  wavetank::cli::add_compare(app);
  wavetank::cli::add_spectrum(app);
  wavetank::cli::add_track(app);
  wavetank::cli::add_calibrate(app);
  wavetank::cli::add_synth_video(app);
  wavetank::cli::add_pipeline(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return wavetank::cli::report_parse_error(app, e);
  } catch (const wavetank::cli::UsageError& e) {
    fmt::print(stderr, "wavetank: error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "wavetank: error: {}\n", e.what());
    return 1;
  }
  return 0;
}
