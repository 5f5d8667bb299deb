// Scene-file atmosphere overrides: each name changes its field, unknown names
// and invalid results are errors that name them.
#include "engine/atmosphere/atmosphere_overrides.hpp"

#include <gtest/gtest.h>

using namespace skyglass::atmosphere;

TEST(AtmosphereOverrides, ScalesAndValuesChangeTheirFieldsOnly) {
  const AtmosphereParameters base = earth();
  const AtmosphereParameters p = apply_overrides(base, {{"mie_scattering_scale", 2.0}, {"ground_albedo", 0.8}});
  for (int c = 0; c < 3; ++c) {
    EXPECT_DOUBLE_EQ(p.mie_scattering[c], 2.0 * base.mie_scattering[c]);
    EXPECT_DOUBLE_EQ(p.mie_extinction[c], 2.0 * base.mie_extinction[c]);
    EXPECT_DOUBLE_EQ(p.ground_albedo[c], 0.8);
    EXPECT_DOUBLE_EQ(p.rayleigh_scattering[c], base.rayleigh_scattering[c]);
  }
  EXPECT_DOUBLE_EQ(p.mie_g, base.mie_g);
  EXPECT_LT(visibility_km(p), visibility_km(base));  // more haze, less visibility
}

TEST(AtmosphereOverrides, EveryListedNameIsAccepted) {
  for (const std::string& name : override_names())
    EXPECT_NO_THROW(apply_overrides(earth(), {{name, name == "mie_g" ? 0.7 : name == "ground_albedo" ? 0.3 : name == "sun_angular_radius" ? 0.005 : name.find("height") != std::string::npos ? 2000.0 : 1.5}})) << name;
}

TEST(AtmosphereOverrides, UnknownNamesAndInvalidResultsAreNamedErrors) {
  try {
    apply_overrides(earth(), {{"mie_scatering_scale", 2.0}});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mie_scatering_scale"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("mie_scattering_scale"), std::string::npos);  // the known list
  }
  EXPECT_THROW(apply_overrides(earth(), {{"mie_g", 1.5}}), std::invalid_argument);
  EXPECT_THROW(apply_overrides(earth(), {{"rayleigh_scattering_scale", -1.0}}), std::invalid_argument);
}
