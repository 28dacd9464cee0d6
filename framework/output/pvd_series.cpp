#include "framework/output/pvd_series.hpp"

#include "framework/output/atomic_file.hpp"
#include "framework/output/number_format.hpp"

namespace tlsph {

namespace {
std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}
}  // namespace

std::string PvdSeries::xml() const {
  std::string s =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const auto& d : dataSets_)
    s += "    <DataSet timestep=\"" + exactNumber(d.time) + "\" group=\"\" part=\"" +
         std::to_string(d.part) + "\" name=\"" + xmlEscape(d.name) + "\" file=\"" +
         xmlEscape(d.file) + "\"/>\n";
  s += "  </Collection>\n</VTKFile>\n";
  return s;
}

void PvdSeries::write(const std::string& path) const { writeTextAtomically(path, xml()); }

}  // namespace tlsph
