#pragma once
// Case-file input: every object that reads a section of the case file declares its keys in a
// Schema (type, SI unit, documentation, default, admissible range). The same declaration
// validates the file, produces the error messages and prints `tlsph help NAME`.
//
// An error names file:line:column, the key path, what was found and what was expected, e.g.
//   cases/taylor.yaml:12:14: materials[0].density: found -7870, expected a number > 0 (kg/m^3)
#include <concepts>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "framework/errors.hpp"
#include "framework/types.hpp"

namespace tlsph {

enum class ParamType { Real, Integer, Bool, String, Vec3, RealList, Section, SectionList };
const char* paramTypeName(ParamType type);

struct ParamSpec {
  std::string key;
  ParamType type = ParamType::Real;
  std::string unit;  // SI unit of a number, "1" for dimensionless, "" for non-numbers
  std::string doc;
  bool required = true;
  std::optional<std::string> defaultText;  // default, as YAML text
  std::optional<Real> min, max;
  bool minOpen = false, maxOpen = false;  // open bounds: value must be strictly inside
  std::vector<std::string> choices;       // for strings
  std::string sectionSchema;              // for sections: the help entry that documents it
  bool direction = false;                 // for vectors: must not be [0, 0, 0]
  bool identifier = false;                // for strings: a name used in file and column names

  // Builder methods, chained after Schema::add...
  ParamSpec& defaultValue(const std::string& yamlText) {
    required = false;
    defaultText = yamlText;
    return *this;
  }
  ParamSpec& defaultValue(Real v);
  // A boolean default (without this, `true` would silently become the number 1).
  template <class B>
    requires std::same_as<B, bool>
  ParamSpec& defaultValue(B v) {
    return defaultValue(std::string(v ? "true" : "false"));
  }
  ParamSpec& optional() {
    required = false;
    return *this;
  }
  ParamSpec& positive() { return atLeast(0.0, true); }
  ParamSpec& nonNegative() { return atLeast(0.0, false); }
  ParamSpec& atLeast(Real v, bool open = false) {
    min = v;
    minOpen = open;
    return *this;
  }
  ParamSpec& atMost(Real v, bool open = false) {
    max = v;
    maxOpen = open;
    return *this;
  }
  // A vector that gives a direction (an axis, a normal), normalised where it is used.
  ParamSpec& nonZero() {
    direction = true;
    return *this;
  }
  // A name that outputs use in file names (frames, checkpoint groups) and history.csv columns:
  // not empty, no '/', '\\', ',', double quote or control character, not "." or "..".
  ParamSpec& name() {
    identifier = true;
    return *this;
  }
  ParamSpec& oneOf(std::vector<std::string> c) {
    choices = std::move(c);
    return *this;
  }
  ParamSpec& documentedBy(std::string entry) {
    sectionSchema = std::move(entry);
    return *this;
  }
  std::string expected() const;  // "a number > 0 (kg/m^3)", used in error messages
};

class Schema {
 public:
  Schema(std::string name, std::string doc) : name_(std::move(name)), doc_(std::move(doc)) {}
  ParamSpec& real(const std::string& key, const std::string& unit, const std::string& doc);
  ParamSpec& integer(const std::string& key, const std::string& doc);
  ParamSpec& boolean(const std::string& key, const std::string& doc);
  ParamSpec& string(const std::string& key, const std::string& doc);
  ParamSpec& vec3(const std::string& key, const std::string& unit, const std::string& doc);
  ParamSpec& reals(const std::string& key, const std::string& unit, const std::string& doc);
  ParamSpec& section(const std::string& key, const std::string& doc);
  ParamSpec& sectionList(const std::string& key, const std::string& doc);

  const std::string& name() const { return name_; }
  const std::string& doc() const { return doc_; }
  const std::deque<ParamSpec>& params() const { return params_; }
  const ParamSpec* find(const std::string& key) const;
  std::string describe() const;  // the text of `tlsph help NAME`

 private:
  ParamSpec& add(const std::string& key, ParamType type, const std::string& unit,
                 const std::string& doc);
  std::string name_, doc_;
  std::deque<ParamSpec> params_;  // deque: references handed out by add() stay valid
};

// Where the input came from: file name and the key paths overridden on the command line.
struct InputSource {
  std::string file;
  std::set<std::string> overridden;  // paths set by --set (their marks are not file positions)
  std::set<std::string> created;     // map keys that only --set put there (a mistyped path)
};

// A section of the case file. Created raw (unchecked) from a YAML node; `validated(schema)`
// checks it against a schema and returns the checked view whose accessors apply defaults.
class Input {
 public:
  Input() = default;
  Input(YAML::Node node, std::shared_ptr<const InputSource> source, std::string path);

  // Loads a case file and applies `key.path=value` overrides. Throws InputError.
  static Input loadFile(const std::string& file, const std::vector<std::string>& overrides = {});
  static Input loadString(const std::string& text, const std::string& name = "<string>",
                          const std::vector<std::string>& overrides = {});

  Input validated(const Schema& schema) const;

  bool has(const std::string& key) const;
  Real real(const std::string& key) const;
  long integer(const std::string& key) const;
  bool boolean(const std::string& key) const;
  std::string string(const std::string& key) const;
  Vec3 vec3(const std::string& key) const;
  std::vector<Real> reals(const std::string& key) const;
  Input section(const std::string& key) const;                // raw: validate it with its schema
  std::vector<Input> sectionList(const std::string& key) const;  // raw elements
  // The `type` key of a section, which picks the schema of polymorphic sections.
  std::string typeName() const;

  const std::string& path() const { return path_; }
  std::string keyPath(const std::string& key) const;
  // "file:line:col" of key (or of this section if key is empty or absent).
  std::string where(const std::string& key = "") const;
  // "file:line:col" of a map key node itself (where() gives its value's), or the --set that
  // created it.
  std::string whereKey(const YAML::Node& keyNode, const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& found,
                         const std::string& expected) const;
  const YAML::Node& node() const { return node_; }
  const std::string& file() const { return source_->file; }

 private:
  const ParamSpec& spec(const std::string& key) const;  // declared spec or programming error
  YAML::Node valueNode(const std::string& key) const;   // the value or its default
  Real number(const YAML::Node& v, const ParamSpec& s, const std::string& key) const;

  YAML::Node node_;
  std::shared_ptr<const InputSource> source_;
  std::string path_;
  std::shared_ptr<const Schema> schema_;  // set on validated views
};

std::string yamlText(const YAML::Node& n);  // a node as one short line, for messages

}  // namespace tlsph
