#pragma once
// Self-registration of named objects (physics modules, thermal integrators, material models,
// exchanges, geometries, tools). Each class registers itself from its own source file with one
// line, so adding one touches nothing else:
//
//   TLSPH_REGISTER(FlowStressRegistry, JohnsonCookFlowStress, "johnson-cook");
//
// The class provides `static Schema schema()` (its keys, which drive validation and help) and a
// constructor `Class(const Input& validated, Args... context)`.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "framework/input.hpp"

namespace tlsph {

// Every registry's entries, by category, for `tlsph help`.
struct HelpEntry {
  std::string category;
  std::string name;
  std::function<Schema()> schema;
};
class HelpIndex {
 public:
  static HelpIndex& instance();
  void add(HelpEntry e) { entries_.push_back(std::move(e)); }
  const std::vector<HelpEntry>& entries() const { return entries_; }
  const HelpEntry* find(const std::string& name) const;
  // Whether `tlsph help name` has something to show: an entry (by name or schema name) or a
  // category of entries.
  bool resolves(const std::string& name) const;

 private:
  std::vector<HelpEntry> entries_;
};

template <class Base, class... Args>
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<Base>(const Input&, Args...)>;
  struct Entry {
    std::function<Schema()> schema;
    Factory make;
  };

  // The category name is the Base's `static constexpr const char* category`.
  static Registry& instance() {
    static Registry r;
    return r;
  }

  template <class T>
  bool add(const std::string& name) {
    entries_[name] = Entry{&T::schema, [](const Input& in, Args... a) {
                             return std::unique_ptr<Base>(new T(in, a...));
                           }};
    HelpIndex::instance().add(HelpEntry{Base::category, name, &T::schema});
    return true;
  }

  bool contains(const std::string& name) const { return entries_.count(name) != 0; }
  std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const auto& [k, v] : entries_) n.push_back(k);
    return n;
  }

  // The schema of a named entry, with the `type` key that selects it.
  Schema schemaOf(const std::string& name) const {
    Schema s = entries_.at(name).schema();
    if (!s.find("type"))
      s.string("type", std::string("which ") + Base::category + " this section configures")
          .oneOf(names());
    return s;
  }

  // Creates the object named by `raw`'s `type` key (or by `name` if given), validating `raw`
  // against its schema first. Unknown names are an InputError listing the known ones.
  std::unique_ptr<Base> create(const Input& raw, Args... args,
                               const std::string& name = "") const {
    std::string type = name.empty() ? raw.typeName() : name;
    auto it = entries_.find(type);
    if (it == entries_.end()) {
      std::string known;
      for (const auto& n : names()) known += (known.empty() ? "" : ", ") + n;
      std::string key = name.empty() ? "type" : "";
      raw.fail(key, "'" + type + "'", std::string("a ") + Base::category + ": one of " + known);
    }
    Schema s = it->second.schema();
    // The type key is implicit in every registered schema when it selects the entry.
    if (name.empty() && !s.find("type"))
      s.string("type", std::string("which ") + Base::category + " this is").oneOf(names());
    return it->second.make(raw.validated(s), args...);
  }

 private:
  std::map<std::string, Entry> entries_;
};

#define TLSPH_CONCAT_INNER(a, b) a##b
#define TLSPH_CONCAT(a, b) TLSPH_CONCAT_INNER(a, b)
#define TLSPH_REGISTER(RegistryType, Class, name)                                     \
  namespace {                                                                          \
  [[maybe_unused]] const bool TLSPH_CONCAT(tlsph_registered_, __LINE__) =             \
      RegistryType::instance().template add<Class>(name);                              \
  }

}  // namespace tlsph
