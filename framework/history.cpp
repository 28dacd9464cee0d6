#include "framework/history.hpp"

#include "framework/errors.hpp"

namespace tlsph {

void HistoryRow::set(const std::string& name, const std::string& unit, Real value) {
  // A second value under one name would replace the first silently: a tool named "tool" wrote
  // its work over the mechanics module's total tool_work.
  if (find(name))
    throw SetupError("history column '" + name +
                     "' is written twice in one row: a tool, body, set or boundary-condition "
                     "name makes it the name of another column; rename one");
  columns_.push_back(Column{name, unit, value});
}

const Real* HistoryRow::find(const std::string& name) const {
  for (const auto& c : columns_)
    if (c.name == name) return &c.value;
  return nullptr;
}

}  // namespace tlsph
