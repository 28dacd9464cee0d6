#include "framework/output/history_writer.hpp"

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "framework/errors.hpp"
#include "framework/output/atomic_file.hpp"
#include "framework/output/number_format.hpp"

namespace tlsph {

namespace {
std::string cell(const std::string& name, const std::string& unit) {
  return name + " [" + unit + "]";
}
}  // namespace

void HistoryWriter::write(Real time, long step, const HistoryRow& row) {
  const std::string where = path_ + ": step " + std::to_string(step) + ": ";
  std::map<std::string, const HistoryRow::Column*> byName;
  for (const auto& c : row.columns()) {
    if (c.name == "time" || c.name == "step")
      throw SetupError(where + "history column '" + c.name +
                       "' is reserved (history.csv always starts with time and step)");
    if (c.name.find_first_of(",\"\n\r") != std::string::npos ||
        c.unit.find_first_of(",\"\n\r") != std::string::npos)
      throw SetupError(where + "history column '" + c.name + "' [" + c.unit +
                       "]: names and units must not contain commas, quotes or line breaks");
    if (!byName.emplace(c.name, &c).second)
      throw SetupError(where + "history column '" + c.name + "' is recorded twice");
  }

  // The first row defines the columns; they are committed only once the file exists.
  const bool first = header_.empty();
  const std::vector<HistoryRow::Column>& columns = first ? row.columns() : columns_;

  std::string line = exactNumber(time) + "," + std::to_string(step);
  for (const auto& c : columns) {
    auto it = byName.find(c.name);
    if (it == byName.end())
      throw SetupError(where + "history column '" + cell(c.name, c.unit) +
                       "' is missing (the column set is fixed by the first row)");
    if (it->second->unit != c.unit)
      throw SetupError(where + "history column '" + c.name + "' changed unit from '" + c.unit +
                       "' to '" + it->second->unit + "'");
    line += ',';  // (two appends: `"," + string` trips a false -Wrestrict in GCC 12)
    line += exactNumber(it->second->value);
    byName.erase(it);
  }
  if (!byName.empty()) {
    const auto& extra = *byName.begin()->second;
    throw SetupError(where + "history column '" + cell(extra.name, extra.unit) +
                     "' was not in the first row (the column set is fixed by the first row)");
  }
  line += "\n";

  if (first) {
    std::vector<std::string> header = {cell("time", "s"), cell("step", "1")};
    for (const auto& c : columns) header.push_back(cell(c.name, c.unit));
    std::string head;
    for (const auto& h : header) head += (head.empty() ? "" : ",") + h;
    writeTextAtomically(path_, head + "\n" + line);
    columns_ = columns;
    header_ = std::move(header);
  } else {
    appendRecord(path_, line);
  }
  ++rows_;
}

void HistoryWriter::resume(long step, const HistoryRow* expected) {
  std::ifstream in(path_);
  if (!in) return;
  std::string head, line;
  if (!std::getline(in, head) || head.empty())
    throw SetupError(path_ + ": cannot continue it: no header line");
  std::vector<std::string> header;
  std::vector<HistoryRow::Column> columns;
  std::stringstream cells(head);
  std::string c;
  while (std::getline(cells, c, ',')) {
    const auto open = c.rfind(" [");
    if (open == std::string::npos || c.back() != ']')
      throw SetupError(path_ + ": cannot continue it: header cell '" + c +
                       "' is not of the form 'name [unit]'");
    header.push_back(c);
    if (header.size() > 2)
      columns.push_back({c.substr(0, open), c.substr(open + 2, c.size() - open - 3), 0.0});
  }
  if (header.size() < 2 || header[0] != cell("time", "s") || header[1] != cell("step", "1"))
    throw SetupError(path_ + ": cannot continue it: the header does not start with time, step");
  if (expected) {
    std::set<std::string> had(header.begin() + 2, header.end()), now;
    for (const auto& col : expected->columns()) now.insert(cell(col.name, col.unit));
    std::string missing, added;
    for (const auto& h : had)
      if (!now.count(h)) missing += (missing.empty() ? "" : ", ") + h;
    for (const auto& h : now)
      if (!had.count(h)) added += (added.empty() ? "" : ", ") + h;
    if (!missing.empty() || !added.empty())
      throw InputError(path_ + ": found history columns that the restarted case " +
                       (missing.empty() ? "" : "no longer writes (" + missing + ")") +
                       (missing.empty() || added.empty() ? "" : " and ") +
                       (added.empty() ? "" : "writes anew (" + added + ")") +
                       ", expected the same columns: a restart continues the run's outputs "
                       "(drop the --set that changes the metrics, tools, conditions or modules)");
  }
  std::string kept = head + "\n";
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    const auto a = line.find(',');
    if (a == std::string::npos) continue;  // not a complete row
    const auto b = line.find(',', a + 1);
    long rowStep = 0;
    try {
      rowStep = std::stol(line.substr(a + 1, b == std::string::npos ? b : b - a - 1));
    } catch (const std::exception&) {
      continue;
    }
    if (rowStep > step) break;  // rows are in step order
    kept += line + "\n";
    ++rows;
  }
  in.close();
  writeTextAtomically(path_, kept);
  header_ = std::move(header);
  columns_ = std::move(columns);
  rows_ = rows;
}

}  // namespace tlsph
