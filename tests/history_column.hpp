#pragma once
// Test support: one column of a run's history.csv, by its header cell with the unit, e.g.
// "top_bar_force_z [N]" (the verification tests read tool and contact forces this way).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace tlsph::testing {

inline std::vector<double> historyColumn(const std::filesystem::path& out,
                                         const std::string& header) {
  std::ifstream in(out / "history.csv");
  std::string line, cell;
  std::getline(in, line);
  std::stringstream hs(line);
  int index = -1;
  for (int k = 0; std::getline(hs, cell, ','); ++k)
    if (cell == header) index = k;
  EXPECT_GE(index, 0) << "no column " << header << " in " << (out / "history.csv");
  std::vector<double> v;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    for (int k = 0; std::getline(ls, cell, ','); ++k)
      if (k == index) v.push_back(std::stod(cell));
  }
  return v;
}

}  // namespace tlsph::testing
