// Particles read from a file: CSV (x,y,z[,volume] in metres) or VTU (points, optional point
// array "volume"). Also the `file` geometry that uses it.
#include <cmath>
#include <fstream>
#include <sstream>

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "framework/geometry.hpp"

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
             "spacing^3. As a region, selects nothing (use a shape).");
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
    try {
      return readParticleFile(path_, dr * dr * dr);
    } catch (const InputError& e) {
      throw InputError(in_.where("path") + ": " + in_.keyPath("path") + ": " + e.what());
    }
  }
  Real volume() const override { return 0.0; }
  bool contains(const Vec3&) const override { return false; }

 private:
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
