// A run's ParaView collection file (OUT/snapshots.pvd, OUT/moorings.pvd): one <DataSet> per
// output file with its physical time, so ParaView's time axis is the simulated time and not the
// file number. Format: ParaView's "PVD" collection (VTKFile type="Collection"; DataSet timestep,
// part, file), as ParaView's own writers and DualSPHysics users' scripts produce it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace wavetank::solver::io {

class PvdCollection {
 public:
  struct Entry {
    std::uint64_t index;  ///< the snapshot's number, NNNN of its file part_NNNN.vtu
    double time;          ///< physical time [s]
    std::string file;     ///< relative to the .pvd's folder
  };

  /// The collection FILE. A new run starts it empty (an older file is replaced); a resumed
  /// one (`resume`) keeps the entries of the snapshots before `next_index`, those the
  /// checkpoint's run had written, and drops any later one (written after the checkpoint, it is
  /// written again by the resumed run), so every snapshot is listed once. A file that is not a
  /// collection throws std::runtime_error naming it.
  /// `stem`: the files' names are STEM_NNNN.EXT, NNNN the index (the particle snapshots'
  /// part_NNNN.vtu; the mooring lines' moorings_NNNN.vtp).
  PvdCollection(std::filesystem::path file, bool resume, std::uint64_t next_index,
                std::string stem = "part");

  /// Adds (or replaces) the entry of snapshot `index` and rewrites the file atomically
  /// (temporary file, then rename). Throws std::runtime_error with the path on a failed write.
  void add(std::uint64_t index, double time, const std::string& relative_file);

  const std::vector<Entry>& entries() const { return entries_; }

 private:
  void write() const;
  std::filesystem::path file_;
  std::string stem_;
  std::vector<Entry> entries_;
};

}  // namespace wavetank::solver::io
