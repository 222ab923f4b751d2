// Input hashing: a stage is up to date when the hash of everything it reads (file bytes and
// parameters) equals the one recorded when it last succeeded. FNV-1a 64-bit (Fowler, Noll, Vo;
// IETF draft-eastlake-fnv) is enough to notice a change; it is not a security measure.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace wavetank::pipeline {

/// FNV-1a 64 of the bytes, continuing from `h`.
std::uint64_t fnv1a(const std::string& bytes, std::uint64_t h = 14695981039346656037ull);
/// FNV-1a 64 of a file's bytes (std::runtime_error naming the file when it cannot be read).
std::uint64_t hash_file(const std::filesystem::path& file);
/// 16 hex digits.
std::string hex(std::uint64_t h);

/// What a finished stage recorded: its input hash and named results (run time, particles).
struct Stamp {
  std::string inputs;                         ///< hex hash of the inputs
  std::map<std::string, std::string> values;  ///< e.g. "wall_seconds" -> "83.2"
};

/// Reads DIR/NAME.stamp; nullopt when absent or unreadable (the stage then runs).
std::optional<Stamp> read_stamp(const std::filesystem::path& file);
/// Writes it (key=value lines), creating the folder.
void write_stamp(const std::filesystem::path& file, const Stamp& s);

}  // namespace wavetank::pipeline
