// ParaView .pvd collection of the run's snapshots (include/wavetank/solver/io/pvd_collection.hpp).
#include "wavetank/solver/io/pvd_collection.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include <fmt/core.h>
#include <pugixml.hpp>

namespace wavetank::solver::io {

namespace fs = std::filesystem;

PvdCollection::PvdCollection(fs::path file, bool resume, std::uint64_t next_index, std::string stem)
    : file_(std::move(file)), stem_(std::move(stem)) {
  if (!resume || !fs::exists(file_)) return;
  pugi::xml_document doc;
  const pugi::xml_parse_result r = doc.load_file(file_.c_str());
  const pugi::xml_node coll = doc.child("VTKFile").child("Collection");
  if (!r || !coll)
    throw std::runtime_error(
        fmt::format("resume: {} is not a ParaView collection (<VTKFile type=\"Collection\">): {}",
                    file_.string(), r ? "no <Collection>" : r.description()));
  for (const pugi::xml_node ds : coll.children("DataSet")) {
    const std::string name = ds.attribute("file").value();
    const auto at = name.rfind(stem_ + "_");
    if (at == std::string::npos)
      throw std::runtime_error(
          fmt::format("resume: {}: a <DataSet> file '{}' that is not one of "
                      "the run's files ({}_NNNN)",
                      file_.string(), name, stem_));
    const std::uint64_t index = std::strtoull(name.c_str() + at + stem_.size() + 1, nullptr, 10);
    if (index >= next_index) continue;
    entries_.push_back({index, ds.attribute("timestep").as_double(), ds.attribute("file").value()});
  }
}

void PvdCollection::add(std::uint64_t index, double time, const std::string& relative_file) {
  std::erase_if(entries_, [&](const Entry& e) { return e.index == index; });
  entries_.push_back({index, time, relative_file});
  std::sort(entries_.begin(), entries_.end(),
            [](const Entry& a, const Entry& b) { return a.index < b.index; });
  write();
}

void PvdCollection::write() const {
  const fs::path tmp = file_.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::trunc);
    f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
         "byte_order=\"LittleEndian\">\n<Collection>\n";
    // One part per time: ParaView's reader makes a multiblock of several parts at one time.
    for (const Entry& e : entries_)
      f << fmt::format("<DataSet timestep=\"{:.17g}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                       e.time, e.file);
    f << "</Collection>\n</VTKFile>\n";
    if (!f) throw std::runtime_error("ParaView collection: cannot write " + tmp.string());
  }
  std::error_code ec;
  fs::rename(tmp, file_, ec);
  if (ec)
    throw std::runtime_error("ParaView collection: cannot replace " + file_.string() + " (" +
                             ec.message() + ")");
}

}  // namespace wavetank::solver::io
