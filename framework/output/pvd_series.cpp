#include "framework/output/pvd_series.hpp"

#include <fstream>
#include <stdexcept>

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
std::string xmlUnescape(const std::string& s) {
  static const std::pair<const char*, char> entities[] = {
      {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    bool matched = false;
    if (s[i] == '&')
      for (const auto& [e, c] : entities)
        if (s.compare(i, std::char_traits<char>::length(e), e) == 0) {
          out += c;
          i += std::char_traits<char>::length(e);
          matched = true;
          break;
        }
    if (!matched) out += s[i++];
  }
  return out;
}

}  // namespace

PvdSeries PvdSeries::read(const std::string& path) {
  PvdSeries series;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.find("<DataSet ") == std::string::npos) continue;
    auto attribute = [&](const std::string& key) {
      const std::string k = " " + key + "=\"";
      const auto a = line.find(k);
      const auto b = a == std::string::npos ? a : line.find('"', a + k.size());
      if (b == std::string::npos)
        throw std::runtime_error("cannot continue '" + path + "': no " + key + " in '" + line +
                                 "'");
      return xmlUnescape(line.substr(a + k.size(), b - a - k.size()));
    };
    series.add({std::stod(attribute("timestep")), std::stoi(attribute("part")), attribute("name"),
                attribute("file")});
  }
  return series;
}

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
