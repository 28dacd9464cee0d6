#include "framework/history.hpp"

namespace tlsph {

void HistoryRow::set(const std::string& name, const std::string& unit, Real value) {
  for (auto& c : columns_)
    if (c.name == name) {
      c.value = value;
      return;
    }
  columns_.push_back(Column{name, unit, value});
}

const Real* HistoryRow::find(const std::string& name) const {
  for (const auto& c : columns_)
    if (c.name == name) return &c.value;
  return nullptr;
}

}  // namespace tlsph
