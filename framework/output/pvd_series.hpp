#pragma once
// The ParaView collection file (frames/series.pvd) listing every frame of every body with its
// time, so ParaView opens the whole run as one time series with one block per body.
#include <string>
#include <vector>

#include "framework/types.hpp"

namespace tlsph {

class PvdSeries {
 public:
  struct DataSet {
    Real time;         // s
    int part;          // body index in the scene
    std::string name;  // body name
    std::string file;  // relative to the .pvd's directory
  };

  // The data sets of a series.pvd written by write() (empty if the file does not exist), for a
  // restart that continues the series. std::runtime_error if a DataSet line cannot be parsed.
  static PvdSeries read(const std::string& path);

  void add(DataSet d) { dataSets_.push_back(std::move(d)); }
  const std::vector<DataSet>& dataSets() const { return dataSets_; }
  std::string xml() const;
  // Rewrites the whole collection atomically (it is small: one line per frame and body).
  void write(const std::string& path) const;

 private:
  std::vector<DataSet> dataSets_;
};

}  // namespace tlsph
