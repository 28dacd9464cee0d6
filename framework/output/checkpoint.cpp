#include "framework/output/checkpoint.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "framework/errors.hpp"
#include "framework/output/atomic_file.hpp"

namespace tlsph {

namespace {

// std::vector<Vec3> is written and read as an n x 3 array in place.
static_assert(sizeof(Vec3) == 3 * sizeof(Real), "Vec3 must be 3 packed doubles");

// Owns one HDF5 identifier and closes it with the matching H5?close on every exit path.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// Silences HDF5's own error-stack printing while in scope: our exceptions say which file and
// which object failed, in terms of bodies and fields rather than HDF5 internals.
class QuietHdf5 {
 public:
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

// ---- writing ---------------------------------------------------------------------------------

struct Writer {
  std::string file;  // the final name, for messages (the data goes to a temporary)

  // HDF5 reports a failed write as a negative id; the system call under it left errno (ENOSPC,
  // EFBIG), which says why.
  template <class Id>
  Id check(Id id, const std::string& what) const {
    if (id < 0) {
      const std::string reason = errno != 0 ? std::string(" (") + std::strerror(errno) + ")" : "";
      throw OutputError("cannot write checkpoint '" + file + "': " + what + reason +
                        freeSpaceNote(file));
    }
    return id;
  }

  // HDF5 link names cannot contain '/' (it would create nested groups) and "." means "here".
  void checkName(const std::string& name, const std::string& what) const {
    if (name.empty() || name == "." || name.find('/') != std::string::npos)
      throw std::runtime_error("cannot write checkpoint '" + file + "': " + what + " name '" +
                               name + "' is empty or contains '/'");
  }

  hid_t group(hid_t parent, const std::string& name) const {
    return check(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                 "create group '" + name + "'");
  }

  void attribute(hid_t obj, const std::string& name, hid_t fileType, hid_t memType,
                 const void* value) const {
    Handle space(check(H5Screate(H5S_SCALAR), "create dataspace"), H5Sclose);
    Handle attr(check(H5Acreate2(obj, name.c_str(), fileType, space.get(), H5P_DEFAULT,
                                 H5P_DEFAULT),
                      "create attribute '" + name + "'"),
                H5Aclose);
    check(H5Awrite(attr.get(), memType, value), "write attribute '" + name + "'");
  }

  // Fixed-length, null-terminated string attribute (readable by h5py and h5dump as text).
  void attribute(hid_t obj, const std::string& name, const std::string& value) const {
    Handle type(check(H5Tcopy(H5T_C_S1), "copy string type"), H5Tclose);
    check(H5Tset_size(type.get(), value.size() + 1), "size string type");
    check(H5Tset_strpad(type.get(), H5T_STR_NULLTERM), "pad string type");
    attribute(obj, name, type.get(), type.get(), value.c_str());
  }

  void dataset(hid_t parent, const std::string& name, const std::vector<hsize_t>& dims,
               hid_t fileType, hid_t memType, const void* data, const std::string& unit) const {
    checkName(name, "dataset");
    Handle space(check(dims.empty() ? H5Screate(H5S_SCALAR)
                                    : H5Screate_simple(static_cast<int>(dims.size()),
                                                       dims.data(), nullptr),
                       "create dataspace for '" + name + "'"),
                 H5Sclose);
    Handle set(check(H5Dcreate2(parent, name.c_str(), fileType, space.get(), H5P_DEFAULT,
                                H5P_DEFAULT, H5P_DEFAULT),
                     "create dataset '" + name + "'"),
               H5Dclose);
    hsize_t count = 1;
    for (hsize_t d : dims) count *= d;
    if (count > 0)  // HDF5 refuses a null buffer even for an empty dataset
      check(H5Dwrite(set.get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
            "write dataset '" + name + "'");
    attribute(set.get(), "unit", unit);
  }

  void reals(hid_t parent, const std::string& name, const std::vector<hsize_t>& dims,
             const Real* data, const std::string& unit) const {
    dataset(parent, name, dims, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data, unit);
  }

  void field(hid_t bodyGroup, const FieldStore& fields, const std::string& name) const {
    const FieldInfo& info = fields.info(name);
    const auto n = static_cast<hsize_t>(fields.size());
    std::visit(
        [&](const auto& v) {
          using T = typename std::decay_t<decltype(v)>::value_type;
          if constexpr (std::is_same_v<T, Real>) {
            reals(bodyGroup, name, {n}, v.data(), info.unit);
          } else if constexpr (std::is_same_v<T, Vec3>) {
            reals(bodyGroup, name, {n, 3}, v.empty() ? nullptr : v[0].data(), info.unit);
          } else if constexpr (std::is_same_v<T, Mat3>) {
            std::vector<Real> rowMajor(9 * v.size());  // Eigen stores column-major
            for (std::size_t i = 0; i < v.size(); ++i)
              for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c) rowMajor[9 * i + 3 * r + c] = v[i](r, c);
            reals(bodyGroup, name, {n, 3, 3}, rowMajor.data(), info.unit);
          } else {
            dataset(bodyGroup, name, {n}, H5T_STD_I32LE, H5T_NATIVE_INT32, v.data(), info.unit);
          }
        },
        fields.storage(name));
    Handle set(check(H5Dopen2(bodyGroup, name.c_str(), H5P_DEFAULT), "reopen '" + name + "'"),
               H5Dclose);
    attribute(set.get(), "owner", info.owner);
  }
};

void writeFile(const std::string& tmp, const Writer& w, const Scene& scene,
               const ModuleState& modules) {
  errno = 0;  // so that a failure's errno is the failed write's, not an older call's
  Handle file(w.check(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                      "create '" + tmp + "'"),
              H5Fclose);
  const double time = scene.time;
  const std::int64_t step = scene.step;
  const std::int32_t version = kCheckpointFormatVersion;
  w.attribute(file.get(), "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &time);
  w.attribute(file.get(), "step", H5T_STD_I64LE, H5T_NATIVE_INT64, &step);
  w.attribute(file.get(), "format_version", H5T_STD_I32LE, H5T_NATIVE_INT32, &version);

  Handle bodies(w.group(file.get(), "bodies"), H5Gclose);
  for (const auto& body : scene.bodies) {
    w.checkName(body->name(), "body");
    Handle g(w.group(bodies.get(), body->name()), H5Gclose);
    for (const auto& name : body->fields.names()) w.field(g.get(), body->fields, name);
  }

  Handle tools(w.group(file.get(), "tools"), H5Gclose);
  for (const auto& tool : scene.tools) {
    w.checkName(tool->name(), "tool");
    Handle g(w.group(tools.get(), tool->name()), H5Gclose);
    w.reals(g.get(), "displacement", {3}, tool->displacement().data(), "m");
    w.reals(g.get(), "force", {3}, tool->force.data(), "N");
    w.reals(g.get(), "work", {}, &tool->work, "J");
  }

  Handle mods(w.group(file.get(), "modules"), H5Gclose);
  for (const auto& [module, arrays] : modules) {
    w.checkName(module, "module");
    Handle g(w.group(mods.get(), module), H5Gclose);
    for (const auto& [name, values] : arrays)
      w.reals(g.get(), name, {static_cast<hsize_t>(values.size())}, values.data(), "");
  }
  w.check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), "flush");
}

// ---- reading ---------------------------------------------------------------------------------

struct Reader {
  std::string file;

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError("checkpoint '" + file + "': " + what);
  }

  bool exists(hid_t parent, const std::string& name) const {
    return H5Lexists(parent, name.c_str(), H5P_DEFAULT) > 0;
  }

  std::vector<std::string> children(hid_t groupId) const {
    std::vector<std::string> names;
    H5G_info_t info;
    if (H5Gget_info(groupId, &info) < 0) return names;
    for (hsize_t i = 0; i < info.nlinks; ++i) {
      ssize_t len = H5Lget_name_by_idx(groupId, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0,
                                       H5P_DEFAULT);
      if (len < 0) continue;
      std::string s(static_cast<std::size_t>(len) + 1, '\0');
      H5Lget_name_by_idx(groupId, ".", H5_INDEX_NAME, H5_ITER_INC, i, s.data(), s.size(),
                         H5P_DEFAULT);
      s.resize(static_cast<std::size_t>(len));
      names.push_back(s);
    }
    return names;
  }

  std::string list(const std::vector<std::string>& names) const {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
    return s.empty() ? "none" : s;
  }

  // The group `name` of `parent`; `what` ("body 'bar'") and `where` ("/bodies") for messages.
  hid_t group(hid_t parent, const std::string& name, const std::string& what,
              const std::string& where) const {
    if (!exists(parent, name))
      fail("has no " + what + " (" + where + " holds: " + list(children(parent)) + ")");
    hid_t g = H5Gopen2(parent, name.c_str(), H5P_DEFAULT);
    if (g < 0) fail("cannot open " + what);
    return g;
  }

  template <class T>
  T attribute(hid_t obj, const std::string& name, hid_t memType) const {
    if (H5Aexists(obj, name.c_str()) <= 0)
      fail("has no root attribute '" + name + "' (is it a tlsph checkpoint?)");
    Handle attr(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose);
    T value{};
    if (!attr.valid() || H5Aread(attr.get(), memType, &value) < 0)
      fail("cannot read root attribute '" + name + "'");
    return value;
  }

  // Reads dataset `name` of `parent` into `out`, after checking that it exists, is integer or
  // floating point as expected, and has exactly the shape `dims` ({} = scalar). `what` names
  // the dataset in messages ("field 'temperature' of body 'bar'").
  template <class T>
  void dataset(hid_t parent, const std::string& name, const std::vector<hsize_t>& dims,
               const std::string& what, std::vector<T>& out) const {
    if (!exists(parent, name)) fail("has no " + what);
    Handle set(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), H5Dclose);
    if (!set.valid()) fail("cannot open " + what);
    Handle type(H5Dget_type(set.get()), H5Tclose);
    const bool wantInteger = std::is_integral_v<T>;
    const H5T_class_t cls = H5Tget_class(type.get());
    if (cls != (wantInteger ? H5T_INTEGER : H5T_FLOAT))
      fail(what + " is stored as " + (cls == H5T_INTEGER ? "integers" : "non-integers") +
           ", expected " + (wantInteger ? "integers" : "floating-point numbers"));
    Handle space(H5Dget_space(set.get()), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    std::vector<hsize_t> found(rank > 0 ? static_cast<std::size_t>(rank) : 0);
    if (rank > 0) H5Sget_simple_extent_dims(space.get(), found.data(), nullptr);
    if (found != dims) {
      if (!dims.empty() && !found.empty() && found[0] != dims[0] && found.size() == dims.size())
        fail(what + " has " + std::to_string(found[0]) + " entries in the file, but the scene has " +
             std::to_string(dims[0]) + " (particle count mismatch: was the case changed?)");
      fail(what + " has shape " + shape(found) + ", expected " + shape(dims));
    }
    std::size_t count = 1;
    for (hsize_t d : dims) count *= static_cast<std::size_t>(d);
    out.resize(count);
    const hid_t memType = wantInteger ? H5T_NATIVE_INT32 : H5T_NATIVE_DOUBLE;
    if (count > 0 &&
        H5Dread(set.get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
      fail("cannot read " + what);
  }

  static std::string shape(const std::vector<hsize_t>& dims) {
    if (dims.empty()) return "scalar";
    std::string s;
    for (hsize_t d : dims) s += (s.empty() ? "" : " x ") + std::to_string(d);
    return s;
  }
};

// The reference configuration (X, V, m) is built from the case, so a checkpoint's must equal
// it: one written for another geometry, spacing or density would otherwise put its state onto
// this case's neighbour graph and masses. A restart continues a run; it does not change it.
// The tolerance allows a different build's round-off, not a changed input.
bool isReferenceField(const std::string& name) {
  return name == field::kReferencePosition || name == field::kVolume || name == field::kMass;
}
void checkSameReference(const Reader& r, const std::string& what, const std::vector<Real>& file,
                        const Real* scene, int components) {
  Real scale = 0.0;
  for (std::size_t k = 0; k < file.size(); ++k) scale = std::max(scale, std::abs(scene[k]));
  for (std::size_t k = 0; k < file.size(); ++k) {
    if (std::abs(file[k] - scene[k]) <= 1e-9 * scale) continue;
    std::ostringstream os;
    os.precision(12);
    os << what << " differs from the case's at particle " << k / components << ": " << file[k]
       << " in the file, " << scene[k]
       << " from the case (a restart continues the run that wrote the checkpoint: the "
          "bodies' geometry, spacing and density must not change)";
    r.fail(os.str());
  }
}

// Reads one field into a staging buffer; returns the action that copies it into the scene
// (run only once the whole file has been checked). Elements are copied into the existing
// vector so that references modules hold to it stay valid.
std::function<void()> stageField(const Reader& r, hid_t bodyGroup, const std::string& body,
                                 const std::string& name, FieldStore::Storage& storage) {
  const std::string what = "field '" + name + "' of body '" + body + "'";
  return std::visit(
      [&](auto& v) -> std::function<void()> {
        using T = typename std::decay_t<decltype(v)>::value_type;
        const auto n = static_cast<hsize_t>(v.size());
        if constexpr (std::is_same_v<T, Index>) {
          std::vector<std::int32_t> buf;
          r.dataset(bodyGroup, name, {n}, what, buf);
          return [&v, buf = std::move(buf)] { std::copy(buf.begin(), buf.end(), v.begin()); };
        } else {
          std::vector<Real> buf;
          if constexpr (std::is_same_v<T, Real>) {
            r.dataset(bodyGroup, name, {n}, what, buf);
            if (isReferenceField(name)) checkSameReference(r, what, buf, v.data(), 1);
            return [&v, buf = std::move(buf)] { std::copy(buf.begin(), buf.end(), v.begin()); };
          } else if constexpr (std::is_same_v<T, Vec3>) {
            r.dataset(bodyGroup, name, {n, 3}, what, buf);
            if (isReferenceField(name)) checkSameReference(r, what, buf, v.data()->data(), 3);
            return [&v, buf = std::move(buf)] {
              for (std::size_t i = 0; i < v.size(); ++i)
                v[i] = Vec3(buf[3 * i], buf[3 * i + 1], buf[3 * i + 2]);
            };
          } else {
            r.dataset(bodyGroup, name, {n, 3, 3}, what, buf);
            return [&v, buf = std::move(buf)] {
              for (std::size_t i = 0; i < v.size(); ++i)
                for (int a = 0; a < 3; ++a)
                  for (int b = 0; b < 3; ++b) v[i](a, b) = buf[9 * i + 3 * a + b];
            };
          }
        }
      },
      storage);
}

// Tool only exposes its displacement read-only (it changes through move(dt)). Once Tool has a
// setDisplacement(), the saved one is restored; until then a restore that would need to change
// it is refused rather than silently leaving the tool in the wrong place.
template <class T>
std::function<void()> stageDisplacement(const Reader& r, T& tool, const Vec3& d) {
  if constexpr (requires { tool.setDisplacement(d); }) {
    return [&tool, d] { tool.setDisplacement(d); };
  } else {
    if (tool.displacement() != d)
      r.fail("tool '" + tool.name() +
             "' has a non-zero displacement, which this build cannot restore (Tool has no "
             "setDisplacement)");
    return [] {};
  }
}

}  // namespace

void writeCheckpoint(const std::string& path, const Scene& scene, const ModuleState& modules) {
  QuietHdf5 quiet;
  const Writer w{path};
  writeAtomically(path, [&](const std::string& tmp) { writeFile(tmp, w, scene, modules); });
}

ModuleState readCheckpoint(const std::string& path, Scene& scene) {
  QuietHdf5 quiet;
  const Reader r{path};
  if (!std::filesystem::exists(path)) r.fail("no such file");
  if (H5Fis_hdf5(path.c_str()) <= 0) r.fail("not an HDF5 file");
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  // The signature was read (H5Fis_hdf5) but the file is not: cut short or damaged (a copy that
  // stopped part-way; tlsph itself writes it to a temporary and renames it whole).
  if (!file.valid()) r.fail("cannot open it: an HDF5 file that is truncated or damaged");

  const auto version = r.attribute<std::int32_t>(file.get(), "format_version", H5T_NATIVE_INT32);
  if (version != kCheckpointFormatVersion)
    r.fail("has format version " + std::to_string(version) + ", this build reads version " +
           std::to_string(kCheckpointFormatVersion));
  const auto time = r.attribute<double>(file.get(), "time", H5T_NATIVE_DOUBLE);
  const auto step = r.attribute<std::int64_t>(file.get(), "step", H5T_NATIVE_INT64);

  std::vector<std::function<void()>> commits;
  if (!scene.bodies.empty()) {
    Handle bodies(r.group(file.get(), "bodies", "group /bodies", "/"), H5Gclose);
    for (auto& body : scene.bodies) {
      Handle g(r.group(bodies.get(), body->name(), "body '" + body->name() + "'", "/bodies"),
               H5Gclose);
      for (const auto& name : body->fields.names())
        commits.push_back(
            stageField(r, g.get(), body->name(), name, body->fields.storage(name)));
    }
  }
  if (!scene.tools.empty()) {
    Handle tools(r.group(file.get(), "tools", "group /tools", "/"), H5Gclose);
    for (auto& tool : scene.tools) {
      const std::string what = "tool '" + tool->name() + "'";
      Handle g(r.group(tools.get(), tool->name(), what, "/tools"), H5Gclose);
      std::vector<Real> d, f, work;
      r.dataset(g.get(), "displacement", {3}, "displacement of " + what, d);
      r.dataset(g.get(), "force", {3}, "force of " + what, f);
      r.dataset(g.get(), "work", {}, "work of " + what, work);
      commits.push_back(stageDisplacement(r, *tool, Vec3(d[0], d[1], d[2])));
      commits.push_back([&tool = *tool, f, w = work[0]] {
        tool.force = Vec3(f[0], f[1], f[2]);
        tool.work = w;
      });
    }
  }

  ModuleState modules;
  if (r.exists(file.get(), "modules")) {
    Handle mods(r.group(file.get(), "modules", "group /modules", "/"), H5Gclose);
    for (const auto& module : r.children(mods.get())) {
      Handle g(r.group(mods.get(), module, "module '" + module + "'", "/modules"), H5Gclose);
      for (const auto& name : r.children(g.get())) {
        const std::string what = "array '" + name + "' of module '" + module + "'";
        Handle set(H5Dopen2(g.get(), name.c_str(), H5P_DEFAULT), H5Dclose);
        Handle space(H5Dget_space(set.get()), H5Sclose);
        if (!set.valid() || H5Sget_simple_extent_ndims(space.get()) != 1)
          r.fail(what + " is not a 1-D dataset");
        hsize_t n = 0;
        H5Sget_simple_extent_dims(space.get(), &n, nullptr);
        r.dataset(g.get(), name, {n}, what, modules[module][name]);
      }
    }
  }

  for (auto& commit : commits) commit();
  scene.time = time;
  scene.step = static_cast<long>(step);
  return modules;
}

}  // namespace tlsph
