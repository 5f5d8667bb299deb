// The transparency registration table: every technique of skyglass::Transparency
// has one row, names round-trip, and the factory builds each (on a NoDevice
// context) as the node that reports that name.
#include "passes/transparency/technique_registry.hpp"
#include "engine/core/context.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace skyglass::passes {
namespace {

constexpr Transparency k_all[] = {Transparency::Forward, Transparency::Wboit, Transparency::LinkedList,
                                  Transparency::Reference, Transparency::Inferred};

TEST(TechniqueRegistry, EveryTechniqueHasOneRowAndNamesRoundTrip) {
  EXPECT_EQ(techniques().size(), std::size(k_all));
  std::set<std::string> names;
  for (Transparency t : k_all) {
    const std::string_view name = technique_name(t);
    EXPECT_NE(name, "unknown");
    EXPECT_TRUE(names.insert(std::string(name)).second) << "duplicate name " << name;
    EXPECT_EQ(parse_technique(name), t) << name;
  }
  EXPECT_EQ(parse_technique("Wboit"), std::nullopt);  // names are exact
  EXPECT_EQ(parse_technique(""), std::nullopt);
  EXPECT_EQ(technique_names("|"), "forward|wboit|linked-list|reference|inferred");
}

TEST(TechniqueRegistry, TheFactoryBuildsTheNodeOfEachRow) {
  core::Context ctx{core::NoDevice{}};
  for (const TechniqueEntry& e : techniques()) {
    TransparencySettings s;
    s.technique = e.technique;
    const auto node = make_transparency(ctx, s);
    ASSERT_NE(node, nullptr) << e.name;
    EXPECT_EQ(node->stats().technique, e.name);
  }
  TransparencySettings unknown;
  unknown.technique = static_cast<Transparency>(99);
  EXPECT_THROW(make_transparency(ctx, unknown), std::invalid_argument);
}

}  // namespace
}  // namespace skyglass::passes
