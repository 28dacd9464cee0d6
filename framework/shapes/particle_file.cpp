// Particles read from a file: CSV (x,y,z[,volume] in metres) or VTU (points, optional point
// array "volume"). Also the `file` geometry that uses it.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "framework/geometry.hpp"
#include "framework/neighbour_graph.hpp"

namespace tlsph {
namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    auto b = cell.find_first_not_of(" \t\r");
    auto e = cell.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  return out;
}

ParticleCloud readCsv(const std::string& path, Real defaultVolume) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the particle file");
  std::string line;
  long lineNo = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++lineNo;
    // Spreadsheets' "CSV UTF-8" starts with a byte-order mark, invisible in the message's
    // "found header" beside the expected one.
    if (lineNo == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
    if (line.empty() || line[0] == '#') continue;
    header = splitCsv(line);
    break;
  }
  const bool hasVolume = header.size() == 4 && header[3] == "volume";
  if (header.size() < 3 || header[0] != "x" || header[1] != "y" || header[2] != "z" ||
      (header.size() == 4 && !hasVolume) || header.size() > 4)
    throw InputError(path + ":" + std::to_string(lineNo) +
                     ": found header '" + line + "', expected 'x,y,z' or 'x,y,z,volume' (m, m^3)");
  ParticleCloud c;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty() || line[0] == '#') continue;
    auto cells = splitCsv(line);
    if (cells.size() != header.size())
      throw InputError(path + ":" + std::to_string(lineNo) + ": found " +
                       std::to_string(cells.size()) + " values, expected " +
                       std::to_string(header.size()));
    Real v[4] = {0, 0, 0, defaultVolume};
    for (std::size_t k = 0; k < cells.size(); ++k) {
      char* end = nullptr;
      v[k] = std::strtod(cells[k].c_str(), &end);
      if (cells[k].empty() || *end != '\0' || !std::isfinite(v[k]))
        throw InputError(path + ":" + std::to_string(lineNo) + ": column " + header[k] +
                         ": found '" + cells[k] + "', expected a finite number");
    }
    if (!(v[3] > 0.0))
      throw InputError(path + ":" + std::to_string(lineNo) + ": volume: found " + cells[3] +
                       ", expected a positive volume (m^3)");
    c.X.emplace_back(v[0], v[1], v[2]);
    c.V.push_back(v[3]);
  }
  return c;
}

ParticleCloud readVtu(const std::string& path, Real defaultVolume) {
  {
    std::ifstream probe(path);
    if (!probe) throw InputError(path + ": cannot open the particle file");
  }
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  // A file VTK cannot read is reported below with its name; VTK's own lines would come first.
  reader->GlobalWarningDisplayOff();
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  if (reader->GetErrorCode() != 0 || !grid || grid->GetNumberOfPoints() == 0)
    throw InputError(path + ": not a readable VTU file with points");
  vtkDataArray* vol = grid->GetPointData()->GetArray("volume");
  ParticleCloud c;
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i) {
    double p[3];
    grid->GetPoint(i, p);
    const Real v = vol ? vol->GetTuple1(i) : defaultVolume;
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]) || !(v > 0.0))
      throw InputError(path + ": point " + std::to_string(i) +
                       ": found a non-finite position or non-positive volume, expected finite "
                       "coordinates (m) and volume > 0 (m^3)");
    c.X.emplace_back(p[0], p[1], p[2]);
    c.V.push_back(v);
  }
  return c;
}

class FileGeometry : public Geometry {
 public:
  static Schema schema() {
    Schema s("file",
             "Particles read from a file: CSV with header x,y,z[,volume] (m, m^3) or VTU "
             "(points, optional point array 'volume'). Without volumes each particle gets "
             "spacing^3. The body's spacing must be the file's particle distance (median "
             "nearest neighbour, 0.8 to 1.25 times it; 0.6 to 1.5 with volumes) and the median "
             "volume within a factor 2 of spacing^3. As a region, selects nothing (use a "
             "shape).");
    s.string("path", "particle file, relative to the case file's folder");
    return s;
  }
  explicit FileGeometry(const Input& in) : in_(in), path_(in.string("path")) {
    if (!path_.empty() && path_[0] != '/') {
      auto slash = in.file().find_last_of('/');
      if (slash != std::string::npos) path_ = in.file().substr(0, slash + 1) + path_;
    }
  }
  // An error in the file is prefixed with the case key that named it, so that a case with
  // several particle files says which body's file is wrong.
  ParticleCloud fill(Real dr) const override {
    ParticleCloud c;
    try {
      c = readParticleFile(path_, dr * dr * dr);
    } catch (const InputError& e) {
      throw InputError(in_.where("path") + ": " + in_.keyPath("path") + ": " + e.what());
    }
    checkAgainstSpacing(c, dr);
    return c;
  }
  Real volume() const override { return 0.0; }
  bool contains(const Vec3&) const override { return false; }

 private:
  // The body's spacing sets the smoothing length and, without a volume column, every particle's
  // volume; the file's volumes set the masses. Neither was checked by reading: a spacing twice
  // the file's particle distance gave 8x the mass and ran, and volumes in mm^3 made the step
  // collapse with a hint about compression. Both are compared, as medians, with the file's own
  // particle distance (the nearest neighbour's; exactly the spacing on a lattice), to within a
  // factor 2 in volume (0.8 to 1.25 in length). With volumes from the file the spacing only sets
  // h, and an irregular point set's nearest neighbour is closer than its mean spacing: the
  // distance may then be 0.6 to 1.5 times the spacing.
  void checkAgainstSpacing(const ParticleCloud& c, Real dr) const {
    const std::size_t n = c.X.size();
    if (n < 2) return;
    auto fail = [&](const std::string& what) {
      throw InputError(in_.where("path") + ": " + in_.keyPath("path") + ": '" + path_ + "': " +
                       what);
    };
    auto median = [](std::vector<Real> v) {
      std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
      return v[v.size() / 2];
    };
    const Real defaultVolume = dr * dr * dr;
    const bool ownVolumes =
        std::any_of(c.V.begin(), c.V.end(), [&](Real v) { return v != defaultVolume; });
    const Real low = ownVolumes ? 0.6 : 0.8, high = ownVolumes ? 1.5 : 1.25;
    const NeighbourGraph graph = NeighbourGraph::build(c.X, 1.5 * dr);
    std::vector<Real> nearest(n, std::numeric_limits<Real>::infinity());
    for (Index i = 0; i < static_cast<Index>(n); ++i)
      for (auto k = graph.begin(i); k < graph.end(i); ++k)
        nearest[i] = std::min(nearest[i], (c.X[graph.neighbours[k]] - c.X[i]).norm());
    const Real distance = median(nearest);
    if (distance == 0.0) return;  // duplicates: the body's own check names them
    if (!(distance >= low * dr && distance <= high * dr)) {
      std::ostringstream os;
      os << "the particles' median nearest-neighbour distance is ";
      if (std::isfinite(distance))
        os << distance << " m";
      else
        os << "over " << 1.5 * dr << " m (1.5 spacings)";
      os << ", but the body's spacing is " << dr << " m; expected " << low << " to " << high
         << " times the spacing" << (ownVolumes ? "" : " (the file has no volumes: each "
                                                      "particle gets spacing^3)")
         << ": set spacing to the file's particle distance";
      fail(os.str());
    }
    std::vector<Real> sizes(n);
    for (std::size_t i = 0; i < n; ++i) sizes[i] = std::cbrt(c.V[i]);
    const Real size = median(sizes);
    if (!(size >= 0.8 * dr && size <= 1.25 * dr)) {
      std::ostringstream os;
      os << "volume: the median particle volume is " << size * size * size
         << " m^3, expected about spacing^3 = " << defaultVolume << " m^3 (within a factor 2; "
         << "volumes are in m^3, positions in m)";
      fail(os.str());
    }
  }

  Input in_;
  std::string path_;
};

}  // namespace

ParticleCloud readParticleFile(const std::string& path, Real defaultVolume) {
  auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  ParticleCloud c;
  if (ext == "csv")
    c = readCsv(path, defaultVolume);
  else if (ext == "vtu")
    c = readVtu(path, defaultVolume);
  else
    throw InputError(path + ": found extension '." + ext + "', expected .csv or .vtu");
  if (c.X.empty()) throw InputError(path + ": the particle file has no particles");
  return c;
}

TLSPH_REGISTER(GeometryRegistry, FileGeometry, "file")
}  // namespace tlsph
