// The subcommands of `wavetank`: each cmd_<name>.cpp defines one add_<name>() that declares
// its options on a CLI11 subcommand and sets the callback that runs it.
#pragma once

#include <CLI/CLI.hpp>

namespace wavetank::cli {

void add_wave(CLI::App& app);
void add_mooring(CLI::App& app);
void add_case(CLI::App& app);
void add_run(CLI::App& app);
void add_bench(CLI::App& app);
void add_sphere(CLI::App& app);
void add_reflection(CLI::App& app);
void add_decay(CLI::App& app);
void add_compare(CLI::App& app);
void add_spectrum(CLI::App& app);
void add_track(CLI::App& app);
void add_calibrate(CLI::App& app);
void add_synth_video(CLI::App& app);
void add_pipeline(CLI::App& app);

}  // namespace wavetank::cli
