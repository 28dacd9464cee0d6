#include "framework/output/module_state.hpp"

#include <cstring>

#include "framework/errors.hpp"

namespace tlsph {

static_assert(sizeof(Vec3) == 3 * sizeof(Real), "Vec3 must be 3 packed doubles");
static_assert(sizeof(Mat3) == 9 * sizeof(Real), "Mat3 must be 9 packed doubles");

namespace {
template <class T, int K>
std::vector<Real> flatten(const std::vector<T>& v) {
  std::vector<Real> out(K * v.size());
  if (!v.empty()) std::memcpy(out.data(), v.data(), out.size() * sizeof(Real));
  return out;
}
template <class T, int K>
void unflatten(const std::vector<Real>& in, std::vector<T>& v) {
  if (!v.empty()) std::memcpy(static_cast<void*>(v.data()), in.data(), in.size() * sizeof(Real));
}
}  // namespace

void StateWriter::put(const std::string& name, const std::vector<Vec3>& v) {
  arrays_[prefix_ + name] = flatten<Vec3, 3>(v);
}
void StateWriter::put(const std::string& name, const std::vector<Mat3>& v) {
  arrays_[prefix_ + name] = flatten<Mat3, 9>(v);
}

const std::vector<Real>& StateReader::array(const std::string& name, std::size_t expected) const {
  auto it = arrays_.find(prefix_ + name);
  if (it == arrays_.end())
    throw InputError("checkpoint: the state of " + owner_ + " has no array '" + prefix_ + name +
                     "' (was the checkpoint written by another build, or for another case?)");
  if (expected != static_cast<std::size_t>(-1) && it->second.size() != expected)
    throw InputError("checkpoint: array '" + prefix_ + name + "' of " + owner_ + " has " +
                     std::to_string(it->second.size()) + " values, expected " +
                     std::to_string(expected) + " (was the case changed?)");
  return it->second;
}

void StateReader::get(const std::string& name, std::vector<Real>& out) const {
  const auto& a = array(name, out.size());
  std::copy(a.begin(), a.end(), out.begin());
}
void StateReader::get(const std::string& name, std::vector<Vec3>& out) const {
  unflatten<Vec3, 3>(array(name, 3 * out.size()), out);
}
void StateReader::get(const std::string& name, std::vector<Mat3>& out) const {
  unflatten<Mat3, 9>(array(name, 9 * out.size()), out);
}

ModuleArrays withPrefix(const ModuleArrays& arrays, const std::string& prefix) {
  ModuleArrays out;
  for (const auto& [k, v] : arrays)
    if (k.compare(0, prefix.size(), prefix) == 0) out.emplace(k.substr(prefix.size()), v);
  return out;
}

}  // namespace tlsph
