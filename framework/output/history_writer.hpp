#pragma once
// history.csv: one row per history output. Header `name [unit]`, first columns `time [s]` and
// `step [1]`, then the HistoryRow's columns in the order of the first row. Values have 17
// significant digits (they read back bit for bit).
#include <string>
#include <vector>

#include "framework/history.hpp"

namespace tlsph {

class HistoryWriter {
 public:
  explicit HistoryWriter(std::string path) : path_(std::move(path)) {}

  // The first call fixes the column set and (re)creates the file atomically with the header and
  // this row; later calls append one complete line each. A later row with a column missing, an
  // extra column, or a column whose unit changed is a SetupError naming the column (a CSV whose
  // columns shift half-way through would be silently misread).
  void write(Real time, long step, const HistoryRow& row);
  // Continues an existing history.csv (a restart from a checkpoint at `step`): takes the column
  // set from its header, drops the rows after `step` (written after the checkpoint by the run
  // that stopped) and rewrites the file atomically; later write()s append. A missing file is
  // not an error (the next write creates it). SetupError if the header cannot be read.
  // `expected` (if given) is a row of the columns the resumed run will write: if the header's
  // differ (a --set that adds or drops a metric or a tool), an InputError naming them, before
  // the file is touched.
  void resume(long step, const HistoryRow* expected = nullptr);

  const std::string& path() const { return path_; }
  // Header cells, e.g. {"time [s]", "step [1]", "kinetic_energy [J]"}; empty before the first row.
  const std::vector<std::string>& header() const { return header_; }
  std::size_t rows() const { return rows_; }

 private:
  std::string path_;
  std::vector<HistoryRow::Column> columns_;  // as in the first row (values unused)
  std::vector<std::string> header_;
  std::size_t rows_ = 0;
};

}  // namespace tlsph
