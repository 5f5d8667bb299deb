// CPU checks of the parameters, knobs and cache keys (no GPU).
#include "engine/atmosphere/atmosphere_parameters.hpp"
#include "engine/atmosphere/cache_keys.hpp"
#include "engine/atmosphere/gpu_uniforms.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace skyglass::atmosphere {
namespace {

std::string error_of(const AtmosphereParameters& p) {
  try {
    validate(p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

TEST(AtmosphereParameters, DefaultsAreBrunetonsEarthAndValid) {
  const AtmosphereParameters p = earth();
  EXPECT_EQ(p.bottom_radius_m, 6360e3);
  EXPECT_EQ(p.top_radius_m, 6420e3);
  EXPECT_EQ(p.rayleigh_scattering[2], 33.100e-6);
  EXPECT_EQ(p.mie_g, 0.8);
  EXPECT_NO_THROW(validate(p));
  EXPECT_NEAR(resolved_mu_s_min(p, false), std::cos(102.0 * std::numbers::pi / 180.0), 1e-12);
  EXPECT_NEAR(resolved_mu_s_min(p, true), -0.5, 1e-12);
}

TEST(AtmosphereParameters, ValidationNamesEveryBadField) {
  AtmosphereParameters p;
  p.top_radius_m = p.bottom_radius_m - 1;
  p.mie_g = 1.0;
  p.rayleigh_scattering[1] = -1;
  p.ground_albedo[0] = 2;
  const std::string e = error_of(p);
  EXPECT_NE(e.find("top_radius_m"), std::string::npos) << e;
  EXPECT_NE(e.find("mie_g"), std::string::npos) << e;
  EXPECT_NE(e.find("rayleigh_scattering[1]"), std::string::npos) << e;
  EXPECT_NE(e.find("ground_albedo[0]"), std::string::npos) << e;
  AtmosphereParameters q;
  q.bottom_radius_m = -5;
  EXPECT_NE(error_of(q).find("bottom_radius_m"), std::string::npos);
}

TEST(AtmosphereParameters, SettingsValidationNamesTheKnob) {
  LutSettings s;
  s.scattering.mu = 31;
  s.wavelengths = 16;  // not a multiple of 3
  try {
    validate(s);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("scattering.mu"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("wavelengths"), std::string::npos) << e.what();
  }
}

TEST(AtmosphereParameters, VisibilityRoundTripsThroughKoschmieder) {
  const AtmosphereParameters p = with_visibility_km(earth(), 1.0);
  EXPECT_NEAR(visibility_km(p), 1.0, 1e-9);
  EXPECT_NEAR(p.mie_scattering[1] / p.mie_extinction[1], 3.996 / 4.44, 1e-9);
  EXPECT_THROW(with_visibility_km(earth(), 0.0), std::invalid_argument);
  EXPECT_THROW(with_visibility_km(earth(), 1000.0), std::invalid_argument);  // clearer than Rayleigh alone
}

TEST(AtmosphereCacheKeys, EachKeyCoversExactlyItsParameters) {
  const LutSettings s;
  const CacheKeys base = cache_keys(earth(), s);
  AtmosphereParameters albedo = earth();
  albedo.ground_albedo = {0.3, 0.3, 0.3};
  const CacheKeys a = cache_keys(albedo, s);
  EXPECT_EQ(a.transmittance, base.transmittance);
  EXPECT_EQ(a.direct_irradiance, base.direct_irradiance);
  EXPECT_EQ(a.single_scattering, base.single_scattering);
  EXPECT_NE(a.multiple_base, base.multiple_base);

  AtmosphereParameters sun = earth();
  sun.solar_irradiance[0] *= 2;
  const CacheKeys b = cache_keys(sun, s);
  EXPECT_EQ(b.transmittance, base.transmittance);
  EXPECT_NE(b.direct_irradiance, base.direct_irradiance);
  EXPECT_NE(b.single_scattering, base.single_scattering);

  AtmosphereParameters haze = with_visibility_km(earth(), 10.0);
  EXPECT_NE(cache_keys(haze, s).transmittance, base.transmittance);
  LutSettings orders = s;
  orders.orders = 3;
  EXPECT_EQ(cache_keys(earth(), orders).single_scattering, base.single_scattering);
  EXPECT_NE(cache_keys(earth(), orders).multiple_base, base.multiple_base);
  // More wavelengths change every table the renderer reads but its transmittance
  // (kept at the channels' wavelengths); the renderer reconfigures on these keys.
  LutSettings wavelengths = s;
  wavelengths.wavelengths = 15;
  EXPECT_EQ(cache_keys(earth(), wavelengths).transmittance, base.transmittance);
  EXPECT_NE(cache_keys(earth(), wavelengths).single_scattering, base.single_scattering);
  EXPECT_NE(cache_keys(earth(), wavelengths).multiple_base, base.multiple_base);
}

TEST(AtmosphereUniforms, AreInKilometres) {
  const gpu::AtmosphereUniforms u = make_uniforms(earth(), LutSettings{});
  EXPECT_FLOAT_EQ(u.radii.x, 6360.0f);
  EXPECT_FLOAT_EQ(u.rayleigh_scattering.z, 0.0331f);
  EXPECT_FLOAT_EQ(u.rayleigh_scattering.w, 1.0f / 8.0f);
  // A flat spectrum of 1 W m^-2 sr^-1 nm^-1 is ~683 * 106.9 cd m^-2.
  const Rgb k = radiance_to_luminance();
  EXPECT_NEAR((k[0] + k[1] + k[2]) / (683.0 * 106.86), 1.0, 0.01);
}

}  // namespace
}  // namespace skyglass::atmosphere
