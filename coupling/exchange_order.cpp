#include "coupling/exchange_order.hpp"

#include <algorithm>

#include "framework/errors.hpp"

namespace tlsph {

void orderByDataFlow(std::vector<std::unique_ptr<Exchange>>& exchanges) {
  const std::size_t n = exchanges.size();
  auto writesRead = [&](std::size_t a, std::size_t b) {  // does a write something b reads?
    const auto w = exchanges[a]->writes();
    for (const auto& r : exchanges[b]->reads())
      if (std::find(w.begin(), w.end(), r) != w.end()) return true;
    return false;
  };
  std::vector<bool> placed(n, false);
  std::vector<std::unique_ptr<Exchange>> ordered;
  while (ordered.size() < n) {
    bool progress = false;
    for (std::size_t b = 0; b < n && !progress; ++b) {
      if (placed[b]) continue;
      bool ready = true;
      for (std::size_t a = 0; a < n; ++a)
        if (a != b && !placed[a] && writesRead(a, b)) ready = false;
      if (ready) {
        placed[b] = true;
        ordered.push_back(std::move(exchanges[b]));
        progress = true;
      }
    }
    if (!progress) {
      std::string names;
      for (std::size_t k = 0; k < n; ++k)
        if (!placed[k]) names += (names.empty() ? "" : ", ") + exchanges[k]->name();
      throw SetupError("the exchanges " + names +
                       " read each other's fields in a cycle: no order can satisfy them");
    }
  }
  exchanges = std::move(ordered);
}

}  // namespace tlsph
