// `tlsph help`: every entry's schema can be described, and every "see: tlsph help NAME" that a
// schema points to resolves to an entry or a category, so the reference has no dead links.
#include <gtest/gtest.h>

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

TEST(Help, EveryKeyIsDocumented) {
  for (const auto& e : HelpIndex::instance().entries())
    for (const auto& p : e.schema().params())
      EXPECT_FALSE(p.doc.empty()) << e.name << "." << p.key << " has no documentation";
}
