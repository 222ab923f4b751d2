// Test helper: a CSV file's rows as numbers, its one header line skipped (the solver's
// outputs: gauges.csv, awas.csv, the savedt files).
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace wavetank::solver::test {

/// Each row's comma-separated cells as numbers (strtod: a cell that is not a number is 0).
inline std::vector<std::vector<double>> csv_rows(const std::filesystem::path& file) {
  std::ifstream f(file);
  std::string line;
  std::getline(f, line);
  std::vector<std::vector<double>> out;
  while (std::getline(f, line)) {
    std::vector<double> r;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');)
      r.push_back(std::strtod(cell.c_str(), nullptr));
    out.push_back(r);
  }
  return out;
}

}  // namespace wavetank::solver::test
