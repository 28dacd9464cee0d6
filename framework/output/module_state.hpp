#pragma once
// The restart state of a module, an exchange or an integrator beyond the fields: named 1-D arrays
// of doubles, saved in checkpoint.h5 under /modules/<owner>/<name> (checkpoint.hpp). Everything
// the next step depends on goes in (integrator history, accumulators, counters, forces of the
// last step), so that a restart reproduces the uninterrupted run bit for bit.
//
// StateWriter / StateReader pack the usual types without loss: Real as is; integers as doubles
// (exact below 2^53); Vec3 / Mat3 vectors as their raw doubles (3 / 9 per entry, Eigen's own
// storage order). A reader checks names and sizes and throws InputError naming the owner, the
// array, and what was found and expected.
#include <map>
#include <string>
#include <vector>

#include "framework/types.hpp"

namespace tlsph {

// Extra state of one module: named 1-D arrays.
using ModuleArrays = std::map<std::string, std::vector<Real>>;
// Extra state of every module that has some, by module name.
using ModuleState = std::map<std::string, ModuleArrays>;

class StateWriter {
 public:
  // Arrays go to `arrays` as `prefix + name`.
  explicit StateWriter(ModuleArrays& arrays, std::string prefix = "")
      : arrays_(arrays), prefix_(std::move(prefix)) {}
  void put(const std::string& name, Real v) { arrays_[prefix_ + name] = {v}; }
  void put(const std::string& name, long v) { put(name, static_cast<Real>(v)); }
  void put(const std::string& name, int v) { put(name, static_cast<Real>(v)); }
  void put(const std::string& name, bool v) { put(name, v ? 1.0 : 0.0); }
  void put(const std::string& name, const std::vector<Real>& v) { arrays_[prefix_ + name] = v; }
  void put(const std::string& name, const std::vector<Vec3>& v);
  void put(const std::string& name, const std::vector<Mat3>& v);

 private:
  ModuleArrays& arrays_;
  std::string prefix_;
};

class StateReader {
 public:
  // `owner` names the state in messages ("module 'mechanics'").
  StateReader(const ModuleArrays& arrays, std::string owner, std::string prefix = "")
      : arrays_(arrays), owner_(std::move(owner)), prefix_(std::move(prefix)) {}
  bool has(const std::string& name) const { return arrays_.count(prefix_ + name) > 0; }
  // The array `name`; InputError if it is missing or (expected != npos) has another size.
  const std::vector<Real>& array(const std::string& name,
                                 std::size_t expected = static_cast<std::size_t>(-1)) const;
  Real real(const std::string& name) const { return array(name, 1)[0]; }
  long integer(const std::string& name) const { return static_cast<long>(real(name)); }
  bool boolean(const std::string& name) const { return real(name) != 0.0; }
  // Into an existing vector of the right size (element-wise copies: references stay valid).
  void get(const std::string& name, std::vector<Real>& out) const;
  void get(const std::string& name, std::vector<Vec3>& out) const;
  void get(const std::string& name, std::vector<Mat3>& out) const;
  // Into a vector that takes the saved size.
  void getResized(const std::string& name, std::vector<Real>& out) const { out = array(name); }

 private:
  const ModuleArrays& arrays_;
  std::string owner_, prefix_;
};

// The arrays of `arrays` whose names start with `prefix`, with the prefix removed.
ModuleArrays withPrefix(const ModuleArrays& arrays, const std::string& prefix);

}  // namespace tlsph
