// The run's ParaView collection (io/pvd_collection.hpp) and run_status.json (io/run_files.hpp):
// every snapshot listed once with its time across a resume; a status that JSON can read, NaN
// written as null with a note.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "wavetank/solver/io/pvd_collection.hpp"
#include "wavetank/solver/io/run_files.hpp"

namespace fs = std::filesystem;
namespace io = wavetank::solver::io;

namespace {
fs::path fresh(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::vector<std::pair<double, std::string>> read_pvd(const fs::path& file) {
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_file(file.c_str())) << file;
  const pugi::xml_node root = doc.child("VTKFile");
  EXPECT_STREQ(root.attribute("type").value(), "Collection");
  std::vector<std::pair<double, std::string>> out;
  for (const pugi::xml_node ds : root.child("Collection").children("DataSet"))
    out.emplace_back(ds.attribute("timestep").as_double(), ds.attribute("file").value());
  return out;
}
}  // namespace

TEST(PvdCollection, ListsEverySnapshotOnceAcrossAResume) {
  const fs::path d = fresh("pvd_resume"), f = d / "snapshots.pvd";
  {
    io::PvdCollection pvd(f, false, 0);
    for (std::uint64_t i = 0; i < 4; ++i)
      pvd.add(i, 0.02 * double(i) + 1e-4, "snapshots/part_000" + std::to_string(i) + ".vtu");
  }
  ASSERT_EQ(read_pvd(f).size(), 4u);
  // The checkpoint's schedule says snapshot 2 comes next: 2 and 3 were written after it (a run
  // killed later), and the resumed run writes them again.
  io::PvdCollection resumed(f, true, 2);
  EXPECT_EQ(resumed.entries().size(), 2u);
  resumed.add(2, 0.0401, "snapshots/part_0002.vtu");
  resumed.add(3, 0.0602, "snapshots/part_0003.vtu");
  resumed.add(4, 0.0803, "snapshots/part_0004.vtu");
  const auto e = read_pvd(f);
  ASSERT_EQ(e.size(), 5u);
  const double expect[] = {1e-4, 0.0201, 0.0401, 0.0602, 0.0803};
  for (std::size_t i = 0; i < e.size(); ++i) {
    EXPECT_NEAR(e[i].first, expect[i], 1e-15) << i;
    EXPECT_EQ(e[i].second, "snapshots/part_000" + std::to_string(i) + ".vtu");
  }
  EXPECT_FALSE(fs::exists(d / "snapshots.pvd.tmp"));
}

TEST(PvdCollection, ANewRunReplacesAnOldCollection) {
  const fs::path d = fresh("pvd_new"), f = d / "snapshots.pvd";
  io::PvdCollection(f, false, 0).add(7, 1.0, "snapshots/part_0007.vtu");
  io::PvdCollection pvd(f, false, 0);
  pvd.add(0, 0.0, "snapshots/part_0000.vtu");
  ASSERT_EQ(read_pvd(f).size(), 1u);
}

TEST(PvdCollection, AFileThatIsNoCollectionIsRefusedOnResume) {
  const fs::path d = fresh("pvd_bad"), f = d / "snapshots.pvd";
  std::ofstream(f) << "not xml";
  try {
    io::PvdCollection pvd(f, true, 3);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("snapshots.pvd"), std::string::npos) << e.what();
  }
}

TEST(RunStatus, IsJsonWithSchemaUnitsAndNullForNaN) {
  const fs::path d = fresh("status");
  io::write_run_status(d, "failed", std::numeric_limits<double>::quiet_NaN(),
                       std::numeric_limits<double>::infinity(), 12, "a \"quoted\"\nreason");
  std::ifstream in(d / "run_status.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["schema_version"].get<int>(), 1);
  EXPECT_EQ(j["status"], "failed");
  EXPECT_FALSE(j["completed"].get<bool>());
  EXPECT_TRUE(j["t"].is_null());
  EXPECT_TRUE(j["t_end"].is_null());
  EXPECT_EQ(j["steps"].get<int>(), 12);
  EXPECT_EQ(j["reason"], "a \"quoted\" reason");
  EXPECT_EQ(j["units"]["t"], "s");
  ASSERT_TRUE(j["notes"].is_array());
  ASSERT_EQ(j["notes"].size(), 2u);
  EXPECT_NE(j["notes"][0].get<std::string>().find("NaN"), std::string::npos);
  EXPECT_NE(j["notes"][1].get<std::string>().find("infinite"), std::string::npos);

  io::write_run_status(d, "completed", 4.0, 4.0, 100, "");
  std::ifstream in2(d / "run_status.json");
  const nlohmann::json k = nlohmann::json::parse(in2);
  EXPECT_TRUE(k["completed"].get<bool>());
  EXPECT_NEAR(k["t"].get<double>(), 4.0, 1e-15);
  EXPECT_FALSE(k.contains("notes"));
}
