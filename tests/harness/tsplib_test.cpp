// Tests of the TSPLIB reader (EUC_2D, FULL_MATRIX, error messages with file and line) and of the
// TSP benchmark on a few real TSPLIB instances from the shared data folder.
#include "harness/tsplib.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "harness/bench_tsp.h"
#include "testing/errors.h"

namespace asip {
namespace {

std::string ErrorOf(const std::string& text, const std::string& source = "x.tsp") {
  std::istringstream in(text);
  return test::ErrorText<std::runtime_error>([&] { ParseTsplib(in, source); });
}

TEST(TsplibTest, ReadsEuc2dWithNintRounding) {
  std::istringstream in(
      "NAME : tiny\nCOMMENT : a: b\nTYPE : TSP\nDIMENSION : 3\nEDGE_WEIGHT_TYPE : EUC_2D\n"
      "NODE_COORD_SECTION\n2 1.0 1.0\n1 0 0\n3 1.5e0 2\nEOF\n");
  const TsplibProblem p = ParseTsplib(in, "tiny.tsp");
  EXPECT_EQ(p.name, "tiny");
  EXPECT_EQ(p.type, "TSP");
  ASSERT_EQ(p.dimension, 3);
  EXPECT_EQ(p.coords[0], Eigen::Vector2d(0, 0));
  EXPECT_EQ(p.coords[1], Eigen::Vector2d(1, 1));
  const TspInstance inst = p.ToInstance();
  EXPECT_EQ(inst.Cost(0, 1), 1.0);  // nint(1.414)
  EXPECT_EQ(inst.Cost(0, 2), 3.0);  // nint(2.5) rounds half up
  EXPECT_EQ(inst.Cost(1, 2), 1.0);  // nint(1.118)
}

TEST(TsplibTest, ReadsAtspFullMatrixAcrossLines) {
  std::istringstream in(
      "NAME: t3\nTYPE: ATSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\n"
      "EDGE_WEIGHT_FORMAT: FULL_MATRIX \nEDGE_WEIGHT_SECTION\n 9999 1 2\n 3 9999\n 4 5 6 "
      "9999\nEOF\n");
  const TsplibProblem p = ParseTsplib(in, "t3.atsp");
  EXPECT_EQ(p.type, "ATSP");
  const TspInstance inst = p.ToInstance();
  EXPECT_FALSE(inst.symmetric());
  EXPECT_EQ(inst.Cost(0, 1), 1.0);
  EXPECT_EQ(inst.Cost(1, 0), 3.0);
  EXPECT_EQ(inst.Cost(2, 1), 6.0);
  EXPECT_EQ(inst.Cost(1, 1), 0.0);  // the diagonal is ignored
}

TEST(TsplibTest, RejectsWhatItCannotReadNamingFileAndLine) {
  const std::string head = "NAME : a\nTYPE : TSP\nDIMENSION : 2\n";
  EXPECT_EQ(ErrorOf(head + "EDGE_WEIGHT_TYPE : GEO\n"),
            "x.tsp:4: unsupported EDGE_WEIGHT_TYPE 'GEO' (supported: EUC_2D, EXPLICIT)");
  EXPECT_EQ(ErrorOf("TYPE : HCP\n"), "x.tsp:1: unsupported TYPE 'HCP' (supported: TSP, ATSP)");
  EXPECT_EQ(ErrorOf("TYPE : TSP\nDIMENSION : 3\nEDGE_WEIGHT_TYPE : EXPLICIT\n"
                    "EDGE_WEIGHT_FORMAT : UPPER_ROW\n"),
            "x.tsp:4: unsupported EDGE_WEIGHT_FORMAT 'UPPER_ROW' (supported: FULL_MATRIX)");
  EXPECT_EQ(ErrorOf(head + "EDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 1 y\n"),
            "x.tsp:7: expected a number for y of node 2, got 'y'");
  EXPECT_EQ(ErrorOf(head + "EDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n1 0 0\n"),
            "x.tsp:6: file ends before node id 2 of 2");
  EXPECT_EQ(ErrorOf(head + "EDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n1 0 0\n1 1 1\n"),
            "x.tsp:7: node id must be a new integer in 1..2");
  EXPECT_EQ(ErrorOf("TYPE : TSP\nDIMENSION : -4\n"),
            "x.tsp:2: DIMENSION must be a positive integer, got '-4'");
  EXPECT_EQ(ErrorOf("TYPE : TSP\nEDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n"),
            "x.tsp:3: NODE_COORD_SECTION before DIMENSION");
  EXPECT_EQ(ErrorOf(head + "EDGE_WEIGHT_TYPE : EUC_2D\n"), "x.tsp:4: missing NODE_COORD_SECTION");
  EXPECT_EQ(ErrorOf(head + "FOO : 1\n"), "x.tsp:4: unsupported TSPLIB keyword 'FOO'");
  EXPECT_THROW(ReadTsplib("/nonexistent/none.tsp"), std::runtime_error);
}

TEST(TsplibTest, ReadsOptimaAndRejectsBadLines) {
  std::istringstream good("# comment\nberlin52 : 7542\n\nft53: 6905 # trailing\n");
  const auto optima = ParseTsplibOptima(good, "optimal.txt");
  ASSERT_EQ(optima.size(), 2u);
  EXPECT_EQ(optima.at("berlin52"), 7542.0);
  EXPECT_EQ(optima.at("ft53"), 6905.0);
  std::istringstream bad("a : 1\nb 2\n");
  EXPECT_EQ(test::ErrorText<std::runtime_error>([&] { ParseTsplibOptima(bad, "optimal.txt"); }),
            "optimal.txt:2: expected 'name : length', got 'b 2'");
}

std::string SharedTsplibDir() {
#ifdef ASIP_SHARED_DATA_DIR
  return std::string(ASIP_SHARED_DATA_DIR) + "/tsplib";
#else
  return "";
#endif
}

TEST(TsplibTest, SolvesRealInstancesCloseToTheirOptima) {
  const std::string dir = SharedTsplibDir();
  if (dir.empty() || !std::filesystem::exists(dir + "/berlin52.tsp")) {
    GTEST_SKIP() << "TSPLIB data not found at " << dir << " (../shared/data/tsplib)";
  }
  TspBenchOptions opts;
  opts.time_limit_s = 0.0;
  opts.max_iterations = 3000;
  opts.only = {"berlin52", "ftv33", "kroA100"};
  ASSERT_EQ(ListTspBenchFiles(dir, opts).size(), 3u);
  std::vector<std::pair<size_t, size_t>> calls;
  std::vector<std::string> names;
  const TspBenchReport report =
      RunTspBench(dir, opts, [&](size_t done, size_t total, const TspBenchRow& row) {
        calls.emplace_back(done, total);
        names.push_back(row.name);
      });
  ASSERT_EQ(report.rows.size(), 3u);
  EXPECT_EQ(calls, (std::vector<std::pair<size_t, size_t>>{{1, 3}, {2, 3}, {3, 3}}));
  EXPECT_EQ(names, (std::vector<std::string>{"berlin52", "ftv33", "kroA100"}));
  EXPECT_EQ(report.rows[0].name, "berlin52");  // sorted by file name
  EXPECT_EQ(report.rows[1].name, "ftv33");
  EXPECT_EQ(report.rows[1].kind, "atsp");
  EXPECT_EQ(report.rows[1].n, 34);
  for (const auto& row : report.rows) {
    SCOPED_TRACE(row.name);
    EXPECT_GE(row.length, row.best);
    EXPECT_LE(row.gap_pct, 1.0);
  }
  EXPECT_DOUBLE_EQ(report.rows[0].length, 7542.0);  // berlin52 is easy: optimal

  const nlohmann::json j = TspBenchToJson(report);
  ASSERT_EQ(j["instances"].size(), 3u);
  for (const char* key : {"name", "n", "kind", "length", "best", "gap_pct", "time_s"}) {
    EXPECT_TRUE(j["instances"][0].contains(key)) << key;
  }
  EXPECT_TRUE(j["mean_gap_pct_tsp"].is_number());
  EXPECT_TRUE(j["mean_gap_pct_atsp"].is_number());
  EXPECT_TRUE(j["machine"].contains("nproc"));

  std::ostringstream table;
  PrintTspBenchTable(report, table);
  EXPECT_NE(table.str().find("kroA100"), std::string::npos);
  EXPECT_NE(table.str().find("mean gap"), std::string::npos);
}

TEST(TsplibTest, BenchRejectsAMissingFolder) {
  EXPECT_EQ(test::ErrorText<std::runtime_error>([] { RunTspBench("/nonexistent/tsplib"); }),
            "/nonexistent/tsplib: not a folder");
  EXPECT_THROW(ListTspBenchFiles("/nonexistent/tsplib"), std::runtime_error);
}

}  // namespace
}  // namespace asip
