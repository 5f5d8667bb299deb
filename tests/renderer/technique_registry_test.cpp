// The transparency registration table: every technique of skyglass::Transparency
// has one row, names round-trip, the factory builds each (on a NoDevice
// context) as the node that reports that name, and the knobs each technique
// declares are checked and resolved by name.
#include "passes/transparency/technique_registry.hpp"
#include "engine/core/context.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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
  // The build's list (one sample and smoke test per name) is the registry's.
  EXPECT_EQ(technique_names("|"), SKYGLASS_BUILD_TECHNIQUES);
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

// Each knob's default is a value its own spec allows, and techniques that share a
// knob name declare the same spec (one meaning per name).
TEST(TechniqueRegistry, KnobDefaultsAreValidAndSharedNamesAgree) {
  for (const TechniqueEntry& e : techniques())
    for (const KnobSpec& k : e.knobs) {
      EXPECT_EQ(knob_value_error(k, k.default_value), "") << e.name << " " << k.name;
      EXPECT_FALSE(k.help.empty()) << k.name;
      for (const TechniqueEntry& other : techniques())
        for (const KnobSpec& o : other.knobs)
          if (o.name == k.name) {
            EXPECT_EQ(o.help, k.help) << k.name;
            EXPECT_EQ(o.default_value, k.default_value) << k.name;
            EXPECT_EQ(o.min, k.min) << k.name;
            EXPECT_EQ(o.max, k.max) << k.name;
            EXPECT_EQ(o.integer, k.integer) << k.name;
            EXPECT_TRUE(std::equal(o.allowed.begin(), o.allowed.end(), k.allowed.begin(), k.allowed.end())) << k.name;
          }
    }
  std::set<std::string_view> names;
  for (const RegisteredKnob& k : registered_knobs()) EXPECT_TRUE(names.insert(k.spec.name).second) << k.spec.name;
  EXPECT_TRUE(names.count("list-depth") && names.count("inferred-lighting-scale"));
}

TEST(TechniqueRegistry, ResolvingFillsDefaultsKeepsOnlyTheTechniquesKnobsAndRejectsBadOnes) {
  const KnobValues given{{"list-depth", 32}, {"inferred-lighting-scale", 2}};
  const KnobValues list = resolve_knobs(Transparency::LinkedList, given);
  EXPECT_EQ(list.at("list-depth"), 32.0);
  EXPECT_EQ(list.at("list-rounds"), 4.0);  // the default
  EXPECT_EQ(list.count("inferred-lighting-scale"), 0u);
  EXPECT_EQ(resolve_knobs(Transparency::Inferred, given), (KnobValues{{"inferred-lighting-scale", 2}}));
  EXPECT_TRUE(resolve_knobs(Transparency::Wboit, given).empty());

  const auto message = [](Transparency t, const KnobValues& k) -> std::string {
    try {
      resolve_knobs(t, k);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  // A bad value of another technique's knob is an error too: it would bite on the next switch.
  EXPECT_NE(message(Transparency::Wboit, {{"list-depth", 12}}).find("list-depth must be 8, 16 or 32, not 12"),
            std::string::npos);
  EXPECT_NE(message(Transparency::LinkedList, {{"list-rounds", 2.5}}).find("whole number in 1..1024"),
            std::string::npos);
  EXPECT_NE(message(Transparency::LinkedList, {{"list-rounds", 0}}).find("not 0"), std::string::npos);
  EXPECT_NE(message(Transparency::LinkedList, {{"pool-budget-bytes", std::nan("")}}).find("pool-budget-bytes"),
            std::string::npos);
  EXPECT_NE(message(Transparency::LinkedList, {{"depth", 8}}).find("unknown transparency knob 'depth'"),
            std::string::npos);
  EXPECT_EQ(message(Transparency::LinkedList, {{"rerender-on-overflow", 0}}), "");
  EXPECT_NE(message(Transparency::LinkedList, {{"rerender-on-overflow", 0.5}}), "");
}

TEST(TechniqueRegistry, ATechniqueReadingAKnobItDidNotDeclareIsAProgrammingError) {
  constexpr KnobSpec specs[] = {{"a", "a knob", 1, 0, 2, true}};
  EXPECT_EQ(knob({}, specs, "a"), 1.0);
  EXPECT_EQ(knob({{"a", 2}}, specs, "a"), 2.0);
  EXPECT_THROW(knob({{"b", 2}}, specs, "b"), std::logic_error);
}

}  // namespace
}  // namespace skyglass::passes
