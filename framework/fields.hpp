#pragma once
// Per-body particle fields, stored as structure of arrays: one contiguous array per field,
// registered by name and type by the module that owns it. Other modules ask for the fields they
// need by name; asking for a field nobody declared is a SetupError naming both sides.
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "framework/errors.hpp"
#include "framework/types.hpp"

namespace tlsph {

enum class FieldType { Scalar, Vector, Tensor, Integer };

template <class T> struct FieldTypeOf;
template <> struct FieldTypeOf<Real> { static constexpr FieldType value = FieldType::Scalar; };
template <> struct FieldTypeOf<Vec3> { static constexpr FieldType value = FieldType::Vector; };
template <> struct FieldTypeOf<Mat3> { static constexpr FieldType value = FieldType::Tensor; };
template <> struct FieldTypeOf<Index> { static constexpr FieldType value = FieldType::Integer; };

const char* fieldTypeName(FieldType type);

struct FieldInfo {
  std::string name;
  FieldType type;
  std::string owner;  // module (or "framework") that declared it
  std::string unit;   // SI unit, written to outputs
  bool output;        // written to frames
};

class FieldStore {
 public:
  using Storage = std::variant<std::vector<Real>, std::vector<Vec3>, std::vector<Mat3>,
                               std::vector<Index>>;

  FieldStore(std::string body, std::size_t size) : body_(std::move(body)), size_(size) {}

  std::size_t size() const { return size_; }
  const std::string& body() const { return body_; }

  // Declares a field owned by `owner`, filled with `initial`. Declaring the same name twice is a
  // SetupError (two modules would both think they own it).
  template <class T>
  std::vector<T>& declare(const std::string& name, const std::string& owner, const std::string& unit,
                          const T& initial, bool output = true) {
    if (auto it = entries_.find(name); it != entries_.end())
      throw SetupError("field '" + name + "' of body '" + body_ + "' is declared by both '" +
                       it->second.info.owner + "' and '" + owner + "'");
    Entry& e = entries_[name];
    e.info = FieldInfo{name, FieldTypeOf<T>::value, owner, unit, output};
    e.data = std::vector<T>(size_, initial);
    order_.push_back(name);
    return std::get<std::vector<T>>(e.data);
  }

  // The field `name` of type T, needed by `who`. Throws a SetupError that says who needs it and
  // which fields exist if it was never declared or has another type.
  template <class T>
  std::vector<T>& require(const std::string& name, const std::string& who) {
    auto it = entries_.find(name);
    if (it == entries_.end())
      throw SetupError("'" + who + "' needs the " + fieldTypeName(FieldTypeOf<T>::value) +
                       " field '" + name + "' on body '" + body_ +
                       "', but no module declares it (declared: " + declaredList() +
                       "). Enable the module that provides it in the case file.");
    if (it->second.info.type != FieldTypeOf<T>::value)
      throw SetupError("'" + who + "' needs field '" + name + "' of body '" + body_ + "' as a " +
                       fieldTypeName(FieldTypeOf<T>::value) + ", but '" + it->second.info.owner +
                       "' declared it as a " + fieldTypeName(it->second.info.type));
    return std::get<std::vector<T>>(it->second.data);
  }
  template <class T>
  const std::vector<T>& require(const std::string& name, const std::string& who) const {
    return const_cast<FieldStore*>(this)->require<T>(name, who);
  }

  // nullptr when absent (for optional inputs such as a temperature field).
  template <class T>
  std::vector<T>* find(const std::string& name) {
    auto it = entries_.find(name);
    if (it == entries_.end() || it->second.info.type != FieldTypeOf<T>::value) return nullptr;
    return &std::get<std::vector<T>>(it->second.data);
  }
  template <class T>
  const std::vector<T>* find(const std::string& name) const {
    return const_cast<FieldStore*>(this)->find<T>(name);
  }

  bool has(const std::string& name) const { return entries_.count(name) != 0; }
  const FieldInfo& info(const std::string& name) const { return entries_.at(name).info; }
  // Whether a declared field goes to the frames, for a module that can decide only once every
  // module has declared its fields (see MechanicsModule::initialize).
  void setOutput(const std::string& name, bool output) { entries_.at(name).info.output = output; }
  // Names in declaration order (outputs keep that order).
  const std::vector<std::string>& names() const { return order_; }
  const Storage& storage(const std::string& name) const { return entries_.at(name).data; }
  Storage& storage(const std::string& name) { return entries_.at(name).data; }

 private:
  struct Entry {
    FieldInfo info;
    Storage data;
  };
  std::string declaredList() const;

  std::string body_;
  std::size_t size_;
  std::map<std::string, Entry> entries_;  // std::map: references to the arrays stay valid
  std::vector<std::string> order_;
};

}  // namespace tlsph
