// `tlsph help`: every entry's schema can be described, and every "see: tlsph help NAME" that a
// schema points to resolves to an entry or a category, so the reference has no dead links.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include "framework/registry.hpp"

using namespace tlsph;

TEST(Help, EveryReferenceResolves) {
  const auto& index = HelpIndex::instance();
  ASSERT_GT(index.entries().size(), 20u);
  for (const auto& e : index.entries()) {
    const Schema s = e.schema();
    EXPECT_FALSE(s.describe().empty()) << e.name;
    for (const auto& p : s.params())
      if (!p.sectionSchema.empty())
        EXPECT_TRUE(index.resolves(p.sectionSchema))
            << e.category << "/" << e.name << "." << p.key << " refers to '" << p.sectionSchema
            << "', which `tlsph help` does not know";
  }
}

// Defaults are YAML text read only when a key is absent: each must parse as its key's type, or a
// case that leaves the key out would fail at run time.
TEST(Help, EveryDefaultParsesAsItsType) {
  for (const auto& e : HelpIndex::instance().entries()) {
    const Schema schema = e.schema();  // a named copy: the loop must not range over a temporary
    for (const auto& p : schema.params()) {
      if (!p.defaultText) continue;
      const YAML::Node n = YAML::Load(*p.defaultText);
      const std::string where = e.name + "." + p.key + " default '" + *p.defaultText + "'";
      switch (p.type) {
        case ParamType::Real: EXPECT_NO_THROW(n.as<double>()) << where; break;
        case ParamType::Integer: EXPECT_NO_THROW(n.as<long>()) << where; break;
        case ParamType::Bool: EXPECT_NO_THROW(n.as<bool>()) << where; break;
        case ParamType::String: EXPECT_TRUE(n.IsScalar()) << where; break;
        case ParamType::Vec3: EXPECT_TRUE(n.IsSequence() && n.size() == 3) << where; break;
        case ParamType::RealList:
        case ParamType::SectionList: EXPECT_TRUE(n.IsSequence()) << where; break;
        case ParamType::Section: EXPECT_TRUE(n.IsMap()) << where; break;
      }
    }
  }
}

TEST(Help, EveryKeyIsDocumented) {
  for (const auto& e : HelpIndex::instance().entries()) {
    const Schema schema = e.schema();
    for (const auto& p : schema.params())
      EXPECT_FALSE(p.doc.empty()) << e.name << "." << p.key << " has no documentation";
  }
}

// "case" names both a category and the case-file entry; the input errors say "see tlsph help
// case" for the case's keys, so the entry wins (the category printed one line per entry).
TEST(Help, HelpCaseDescribesTheCaseFilesKeys) {
  const std::string out = ::testing::TempDir() + "tlsph_help_case.txt";
  ASSERT_EQ(std::system((std::string(TLSPH_BINARY) + " help case > " + out).c_str()), 0);
  std::ifstream in(out);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* key : {"materials (list of sections", "bodies (list of sections",
                          "time (section"})
    EXPECT_NE(text.find(key), std::string::npos) << key << " in:\n" << text;
}

// An unknown command is named as such, with the commands there are (CLI11 alone said "A
// subcommand is required").
TEST(Help, UnknownCommandIsNamedWithTheCommandsThereAre) {
  const std::string err = ::testing::TempDir() + "tlsph_unknown_command.txt";
  const int status = std::system((std::string(TLSPH_BINARY) + " rnu case.yaml 2> " + err).c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream in(err);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("unknown command 'rnu': expected one of run, check, study, help"),
            std::string::npos)
      << text;
}
