#pragma once
// One row of scalar histories (energies, tool forces, probes) per history output. Modules fill
// named columns with their unit; history.csv writes them as `name_[unit]` headers.
#include <string>
#include <vector>

#include "framework/types.hpp"

namespace tlsph {

class HistoryRow {
 public:
  // Adds a column; SetupError if the row has one of that name already.
  void set(const std::string& name, const std::string& unit, Real value);
  struct Column {
    std::string name, unit;
    Real value;
  };
  const std::vector<Column>& columns() const { return columns_; }
  const Real* find(const std::string& name) const;
  void clear() { columns_.clear(); }

 private:
  std::vector<Column> columns_;
};

}  // namespace tlsph
