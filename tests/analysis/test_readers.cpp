// Readers on a sample of each format (tests/data/analysis/, documented in its README) and on
// each malformed case: the error names the file, line and column.
#include <gtest/gtest.h>

#include <string>

#include "wavetank/analysis/readers.hpp"

namespace an = wavetank::analysis;

namespace {
std::string data(const std::string& f) {
  return std::string(WAVETANK_TEST_DATA) + "/analysis/" + f;
}

/// The message of the exception `fn` throws (empty when none).
template <class F>
std::string error_of(F fn) {
  try {
    fn();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(CsvReader, CommaWithUnitsRow) {
  const auto ts = an::read_csv(data("generic_units_row.csv"));
  ASSERT_EQ(ts.size(), 5u);
  ASSERT_EQ(ts.channels.size(), 2u);
  EXPECT_EQ(ts.channels[0].name, "eta");
  EXPECT_EQ(ts.channels[0].unit, "m");
  EXPECT_NEAR(ts.time[4], 0.20, 1e-12);
  EXPECT_NEAR(ts.channel("paddle").values[3], 0.0081, 1e-12);
}

TEST(CsvReader, SemicolonBracketUnitsAndColumnChoice) {
  an::CsvOptions o;
  o.columns = {"eta_2"};
  const auto ts = an::read_csv(data("generic_semicolon.csv"), o);
  ASSERT_EQ(ts.channels.size(), 1u);
  EXPECT_EQ(ts.channels[0].unit, "m");
  EXPECT_NEAR(ts.channels[0].values[0], -0.002, 1e-12);
  o.columns = {"1"};  // by index: column 1 = eta_1
  EXPECT_NEAR(an::read_csv(data("generic_semicolon.csv"), o).channels[0].values[2], 0.003, 1e-12);
  o.columns = {"nope"};
  const auto msg = error_of([&] { an::read_csv(data("generic_semicolon.csv"), o); });
  EXPECT_NE(msg.find("generic_semicolon.csv:1:1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("eta_1"), std::string::npos) << msg;
}

TEST(CsvReader, TabWithParenthesisUnits) {
  const auto ts = an::read_csv(data("tracked_tab.tsv"));
  ASSERT_EQ(ts.channels.size(), 2u);
  EXPECT_EQ(ts.channel("heave").unit, "m");
  EXPECT_NEAR(ts.channel("heave").values[3], -0.001, 1e-12);
  EXPECT_NEAR(ts.time[2], 0.067, 1e-12);
}

TEST(CsvReader, TrackerOutputWithTextColumnsAndComments) {
  // `wavetank track`'s layout: text status and method beside the numbers, '#' comments.
  const std::string text =
      "# tracked by a test\n"
      "t [s],x [m],surge [m],heave [m],status,method\n"
      "0,0.9,0,0.001,ok,outline\n"
      "# a comment between rows\n"
      "0.033,0.9,0.002,0.003,suspect,template\n"
      "0.067,0.9,0.004,-0.002,ok,outline\n";
  const auto all = an::read_csv_text("track.csv", text);
  ASSERT_EQ(all.channels.size(), 3u);  // x, surge, heave: status and method are text
  EXPECT_NEAR(all.channel("heave").values[2], -0.002, 1e-15);
  EXPECT_NEAR(all.time[1], 0.033, 1e-15);
  an::CsvOptions o;
  o.columns = {"surge"};
  const auto one = an::read_csv_text("track.csv", text, o);
  ASSERT_EQ(one.channels.size(), 1u);
  EXPECT_NEAR(one.channels[0].values[1], 0.002, 1e-15);
  // Asking for a text column is an error naming it, at the file's own line numbers.
  o.columns = {"status"};
  const auto msg = error_of([&] { an::read_csv_text("track.csv", text, o); });
  EXPECT_NE(msg.find("track.csv:3:5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'ok' is not a number"), std::string::npos) << msg;
}

TEST(CsvReader, TheBundledDecayExperimentWithItsCommentLine) {
  an::CsvOptions o;
  o.columns = {"heave"};
  const auto ts = an::read_csv(
      std::string(WAVETANK_SOURCE_DIR) + "/data/nanociem/synthetic/decay_experiment.csv", o);
  ASSERT_GT(ts.size(), 10u);
  // Its first row (the file's line 3): t = 0, heave = 0.02010045 m, the 2 cm release.
  EXPECT_NEAR(ts.time[0], 0.0, 1e-15);
  EXPECT_NEAR(ts.channels[0].values[0], 0.02010045, 1e-12);
}

TEST(CsvReader, DecimalCommaWithSemicolons) {
  // A spreadsheet saved in a Spanish or German locale.
  an::CsvOptions o;
  o.decimal_comma = true;
  const auto ts = an::read_csv_text("es.csv", "tiempo [s];eta [m]\n0;0,0125\n0,02;-0,003\n", o);
  o.time_column = "tiempo";
  const auto named = an::read_csv_text("es.csv", "tiempo [s];eta [m]\n0;0,0125\n0,02;-0,003\n", o);
  EXPECT_NEAR(named.time[1], 0.02, 1e-15);
  EXPECT_NEAR(named.channel("eta").values[0], 0.0125, 1e-15);
  EXPECT_NEAR(named.channel("eta").values[1], -0.003, 1e-15);
  EXPECT_EQ(ts.channels.size(), 1u);
  // Without the option the same file is refused where the comma is; with it, a ','-split
  // header is refused (the comma cannot be both).
  const auto msg =
      error_of([&] { an::read_csv_text("es.csv", "t;eta\n0;0,0125\n1;0,5\n", an::CsvOptions{}); });
  EXPECT_NE(msg.find("es.csv:2:2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("--decimal-comma"), std::string::npos) << msg;
  const auto msg2 = error_of([&] { an::read_csv_text("c.csv", "t,eta\n0,1\n", o); });
  EXPECT_NE(msg2.find("c.csv:1:1"), std::string::npos) << msg2;
  EXPECT_NE(msg2.find("decimal comma"), std::string::npos) << msg2;
}

TEST(DsphReader, MeasureToolElevationWithPositions) {
  const auto ts = an::read_dualsphysics(data("measuretool_elevation.csv"));
  EXPECT_EQ(ts.format, "measuretool_elevation");
  ASSERT_EQ(ts.channels.size(), 3u);  // Part is bookkeeping
  EXPECT_EQ(ts.channels[1].name, "Elevation_1");
  ASSERT_EQ(ts.channels[2].position.size(), 3u);
  EXPECT_NEAR(ts.channels[2].position[0], 1.235, 1e-12);
  EXPECT_NEAR(ts.channels[0].values[3], 0.1333, 1e-12);
  EXPECT_NEAR(ts.time[1], 0.02, 1e-12);
}

TEST(DsphReader, MeasureToolVelocity) {
  const auto ts = an::read_dualsphysics(data("measuretool_velocity.csv"));
  EXPECT_EQ(ts.format, "measuretool_velocity");
  ASSERT_EQ(ts.channels.size(), 6u);
  EXPECT_EQ(ts.channels[3].name, "Vel_1.x");
  EXPECT_EQ(ts.channels[3].unit, "m/s");
  EXPECT_NEAR(ts.channels[3].position[0], 1.135, 1e-12);
  EXPECT_NEAR(ts.channels[3].position[2], 0.08, 1e-12);
  EXPECT_NEAR(ts.channel("Vel_0.z").values[1], 0.004, 1e-12);
}

TEST(DsphReader, GaugesFloatingMooringChrono) {
  const auto swl = an::read_dualsphysics(data("GaugesSWL_wg1.csv"));
  EXPECT_EQ(swl.format, "gauge_swl");
  EXPECT_NEAR(swl.channel("swlz").values[2], 0.1309, 1e-12);
  const auto vel = an::read_dualsphysics(data("GaugesVel_v1.csv"));
  EXPECT_EQ(vel.format, "gauge_vel");
  EXPECT_NEAR(vel.channel("velx").values[1], 0.012, 1e-12);
  const auto fl = an::read_dualsphysics(data("floatinginfo.csv"));
  EXPECT_EQ(fl.format, "floating_info");
  EXPECT_NEAR(fl.channel("Heave").values[2], -0.0009, 1e-12);
  EXPECT_EQ(fl.channel("Pitch").unit, "deg");
  const auto md = an::read_dualsphysics(data("MoorDynPlus_tension.csv"));
  EXPECT_EQ(md.format, "moordyn_tension");
  ASSERT_EQ(md.channels.size(), 2u);  // dt is bookkeeping
  EXPECT_NEAR(md.channel("Fairlead_L0").values[2], 1.01, 1e-12);
  EXPECT_EQ(md.channel("Fairlead_L0").unit, "N");
  const auto ch = an::read_dualsphysics(data("ChronoExchange_mkbound_51.csv"));
  EXPECT_EQ(ch.format, "chrono_exchange");
  EXPECT_NEAR(ch.channel("fcenter.z").values[1], 0.1299997, 1e-12);
  EXPECT_THROW(ch.channel("predictor"), std::invalid_argument);
  // read_series recognises them without being told.
  EXPECT_EQ(an::read_series(data("MoorDynPlus_tension.csv")).format, "moordyn_tension");
  EXPECT_EQ(an::read_series(data("generic_units_row.csv")).format, "csv");
  EXPECT_EQ(an::read_series(data("generic_semicolon.csv")).format, "csv");  // ';', no "time [s]"
  EXPECT_EQ(an::read_series(data("measuretool_elevation.csv")).format, "measuretool_elevation");
}

TEST(DsphReader, NoDataSentinelIsAnError) {
  const auto msg = error_of([] { an::read_dualsphysics(data("GaugesMaxZ_nodata.csv")); });
  EXPECT_NE(msg.find("GaugesMaxZ_nodata.csv:3:2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("no-data"), std::string::npos) << msg;
}

TEST(DsphReader, WrongKindIsAnError) {
  const auto msg = error_of(
      [] { an::read_dualsphysics(data("GaugesSWL_wg1.csv"), an::DsphKind::moordyn_tension); });
  EXPECT_NE(msg.find("gauge_swl"), std::string::npos) << msg;
}

TEST(DatReader, CommaDecimalHeaderLinesCrlf) {
  const auto o = an::parse_dat_mapping("time=0,paddle=1:cm*0.01,eta=2:m");
  EXPECT_EQ(o.columns.size(), 2u);
  const auto ts = an::read_wavemaker_dat(data("wavemaker_comma.dat"), o);
  EXPECT_EQ(ts.format, "dat");
  ASSERT_EQ(ts.size(), 4u);
  EXPECT_NEAR(ts.time[3], 0.06, 1e-12);
  EXPECT_NEAR(ts.channel("paddle").values[2], 0.00295, 1e-12);  // 0,2950 cm
  EXPECT_NEAR(ts.channel("eta").values[3], 0.06, 1e-12);
  bool header_noted = false;
  for (const auto& n : ts.notes)
    header_noted = header_noted || n.find("2 header line") != std::string::npos;
  EXPECT_TRUE(header_noted);
  EXPECT_EQ(an::read_series(data("wavemaker_point.dat"), an::FileFormat::detect, {}, o).size(), 3u);
}

TEST(DatReader, MappingErrors) {
  EXPECT_THROW(an::parse_dat_mapping("paddle=1"), std::invalid_argument);  // no time
  EXPECT_THROW(an::parse_dat_mapping("time=0,eta=x"), std::invalid_argument);
  EXPECT_THROW(an::parse_dat_mapping("time=0"), std::invalid_argument);  // no channel
  const auto o = an::parse_dat_mapping("time=0,eta=5");
  const auto msg = error_of([&] { an::read_wavemaker_dat(data("wavemaker_point.dat"), o); });
  EXPECT_NE(msg.find("wavemaker_point.dat:1:4"), std::string::npos) << msg;
  EXPECT_THROW(an::read_wavemaker_dat(data("wavemaker_point.dat"), an::DatOptions{}),
               std::invalid_argument);
}

// Malformed input: each case names file, line and column.
struct Malformed {
  const char* what;
  const char* text;
  const char* where;  // "name:line:column"
  const char* says;
};

class MalformedCsv : public ::testing::TestWithParam<Malformed> {};

TEST_P(MalformedCsv, ErrorNamesFileLineColumn) {
  const auto& m = GetParam();
  const auto msg = error_of([&] { an::read_csv_text("bad.csv", m.text); });
  ASSERT_FALSE(msg.empty()) << m.what << ": no error";
  EXPECT_NE(msg.find(m.where), std::string::npos) << m.what << ": " << msg;
  EXPECT_NE(msg.find(m.says), std::string::npos) << m.what << ": " << msg;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MalformedCsv,
    ::testing::Values(
        Malformed{"ragged short", "t,a,b\n0,1,2\n1,2\n", "bad.csv:3:3", "ragged"},
        Malformed{"ragged long", "t,a\n0,1\n1,2,3\n", "bad.csv:3:3", "ragged"},
        Malformed{"non-numeric", "t,a\n0,1\n1,abc\n", "bad.csv:3:2", "'abc' is not a number"},
        Malformed{"empty cell", "t;a;b\n0;1;2\n1;;2\n", "bad.csv:3:2", "is not a number"},
        Malformed{"nan", "t,a\n0,1\n1,nan\n", "bad.csv:3:2", "not a finite number"},
        Malformed{"inf", "t,a\n0,inf\n", "bad.csv:2:2", "not a finite number"},
        Malformed{"time decreasing", "t,a\n0,1\n2,2\n1,3\n", "bad.csv:4:1", "not after"},
        Malformed{"time repeated", "t,a\n0,1\n0,2\n", "bad.csv:3:1", "not after"},
        Malformed{"empty file", "", "bad.csv:1:1", "empty"},
        Malformed{"header only", "t,a\n", "bad.csv:1:1", "no data rows"}),
    [](const auto& param_info) {
      std::string n = param_info.param.what;
      for (char& c : n)
        if (c == ' ' || c == '-') c = '_';
      return n;
    });

TEST(MalformedDsph, RaggedAndNanInSemicolonFiles) {
  auto msg = error_of([] {
    an::read_dualsphysics_text("GaugesSWL_x.csv", "time [s];swlz [m]\n0;0.13\n0.01;0.13;7\n");
  });
  EXPECT_NE(msg.find("GaugesSWL_x.csv:3:3"), std::string::npos) << msg;
  msg = error_of([] {
    an::read_dualsphysics_text("GaugesSWL_x.csv", "time [s];swlz [m]\n0;0.13\n0.01;-nan\n");
  });
  EXPECT_NE(msg.find("GaugesSWL_x.csv:3:2"), std::string::npos) << msg;
  msg = error_of([] { an::read_dualsphysics_text("e.csv", ""); });
  EXPECT_NE(msg.find("e.csv:1:1"), std::string::npos) << msg;
}

TEST(MalformedDat, NonNumericAndDecreasingTime) {
  const auto o = an::parse_dat_mapping("time=0,eta=1");
  auto msg = error_of([&] { an::read_wavemaker_dat_text("w.dat", "0.0 1.0\n0.1 x\n", o); });
  EXPECT_NE(msg.find("w.dat:2:2"), std::string::npos) << msg;
  msg = error_of([&] { an::read_wavemaker_dat_text("w.dat", "0.0 1.0\n0.1 2.0\n0.05 1.0\n", o); });
  EXPECT_NE(msg.find("w.dat:3:1"), std::string::npos) << msg;
  msg = error_of([&] { an::read_wavemaker_dat_text("w.dat", "0,0 1.0\n", o); });
  EXPECT_NE(msg.find("decimal mark"), std::string::npos) << msg;
  msg = error_of([&] { an::read_wavemaker_dat_text("w.dat", "\n\n", o); });
  EXPECT_NE(msg.find("w.dat:1:1: empty"), std::string::npos) << msg;
}

TEST(Series, MissingFileIsAnError) {
  const auto msg = error_of([] { an::read_csv("/nonexistent/x.csv"); });
  EXPECT_NE(msg.find("/nonexistent/x.csv"), std::string::npos) << msg;
}
