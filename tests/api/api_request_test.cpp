// The API's CPU side, no device: request checking, the pinhole intrinsics
// projection (OpenCV pixel convention), look-at poses, and fp16 conversion.
#include "engine/api/frame_request.hpp"
#include "engine/api/half.hpp"
#include "skyglass/error.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/quaternion.hpp>

#include <bit>
#include <cmath>
#include <limits>

namespace {

using namespace skyglass;

// Where the view's matrices put world point p, in OpenCV pixel coordinates.
glm::dvec2 project(const scene::ViewSetup& v, const glm::dvec3& p, uint32_t w, uint32_t h) {
  const glm::dvec4 clip = glm::dmat4(v.projection) * glm::dmat4(v.view) * glm::dvec4(p, 1.0);
  const glm::dvec2 ndc(clip.x / clip.w, clip.y / clip.w);
  return {(ndc.x + 1.0) * 0.5 * w - 0.5, (ndc.y + 1.0) * 0.5 * h - 0.5};
}

TEST(ApiRequest, TransparencyNamesRoundTripThroughThePublicApi) {
  for (Transparency t : {Transparency::Forward, Transparency::Wboit, Transparency::LinkedList, Transparency::Reference,
                         Transparency::Inferred}) {
    const std::optional<Transparency> parsed = transparency_from_name(transparency_name(t));
    ASSERT_TRUE(parsed.has_value()) << transparency_name(t);
    EXPECT_EQ(*parsed, t);
  }
  EXPECT_STREQ(transparency_name(Transparency::LinkedList), "linked-list");
  EXPECT_FALSE(transparency_from_name("linked_list").has_value());
}

TEST(ApiRequest, IntrinsicsProjectLikeOpenCv) {
  FrameRequest r;
  r.pose = CameraPose::look_at({1.0, 2.0, 3.0}, {1.0, 2.0, -10.0});  // looks down -Z
  r.intrinsics = Intrinsics{400.0, 380.0, 310.25, 250.75};
  const uint32_t w = 640, h = 480;
  const scene::ViewSetup v = api::view_of(r, w, h);
  for (const glm::dvec3 cam : {glm::dvec3(0.0, 0.0, 5.0), glm::dvec3(1.0, -0.5, 4.0), glm::dvec3(-2.0, 1.0, 7.0)}) {
    // OpenCV camera space: X right, Y down, Z forward = world (x, -y, -z) here.
    const glm::dvec3 world(1.0 + cam.x, 2.0 - cam.y, 3.0 - cam.z);
    const glm::dvec2 expected(400.0 * cam.x / cam.z + 310.25, 380.0 * cam.y / cam.z + 250.75);
    const glm::dvec2 got = project(v, world, w, h);
    EXPECT_NEAR(got.x, expected.x, 1e-3);
    EXPECT_NEAR(got.y, expected.y, 1e-3);
  }
  EXPECT_NEAR(v.yfov, 2.0 * std::atan(240.0 / 380.0), 1e-6);
}

TEST(ApiRequest, CentredIntrinsicsEqualTheFieldOfView) {
  FrameRequest a;
  a.vertical_fov_rad = 0.9;
  FrameRequest b = a;
  const double f = 240.0 / std::tan(0.45);
  b.intrinsics = Intrinsics{f, f, 319.5, 239.5};
  const glm::mat4 pa = api::view_of(a, 640, 480).projection, pb = api::view_of(b, 640, 480).projection;
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row) EXPECT_NEAR(pa[c][row], pb[c][row], 1e-6) << c << "," << row;
}

TEST(ApiRequest, LookAtPointsMinusZAtTheTarget) {
  const CameraPose p = CameraPose::look_at({3.0, 1.0, 2.0}, {-1.0, 0.5, -4.0});
  const glm::dquat q(p.orientation[0], p.orientation[1], p.orientation[2], p.orientation[3]);
  const glm::dvec3 forward = q * glm::dvec3(0, 0, -1);
  const glm::dvec3 want = glm::normalize(glm::dvec3(-4.0, -0.5, -6.0));
  EXPECT_NEAR(glm::length(forward - want), 0.0, 1e-9);
  EXPECT_GT((q * glm::dvec3(0, 1, 0)).y, 0.0);  // no roll: camera up stays up
}

// The code of the skyglass::Error that f throws (Internal when none).
template <class F>
ErrorCode code_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_FALSE(e.message().empty());
    return e.code();
  }
  return ErrorCode::Internal;
}

template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(ApiRequest, BadValuesAreInvalidRequestsNamingTheField) {
  EngineOptions o;
  FrameRequest r;
  r.vertical_fov_rad = 3.2;
  EXPECT_EQ(code_of([&] { api::view_of(r, 64, 36); }), ErrorCode::InvalidRequest);
  EXPECT_NE(message_of([&] { api::view_of(r, 64, 36); }).find("vertical_fov_rad"), std::string::npos);
  r = {};
  r.near_m = 0.0;
  EXPECT_NE(message_of([&] { api::view_of(r, 64, 36); }).find("near_m"), std::string::npos);
  r = {};
  r.far_m = 0.01;
  EXPECT_NE(message_of([&] { api::view_of(r, 64, 36); }).find("far_m"), std::string::npos);
  r = {};
  r.pose.orientation = {0, 0, 0, 0};
  EXPECT_NE(message_of([&] { api::view_of(r, 64, 36); }).find("orientation"), std::string::npos);
  r = {};
  r.intrinsics = Intrinsics{-1.0, 100.0, 32.0, 18.0};
  EXPECT_NE(message_of([&] { api::view_of(r, 64, 36); }).find("intrinsics"), std::string::npos);
  r = {};
  r.sun_direction = Vec3{0, 1, 0};
  r.solar_time = SolarTime{"2024-06-21T12:00:00Z", 48.0, 11.0};
  EXPECT_NE(message_of([&] { api::settings_of(r, o, nullptr); }).find("not both"), std::string::npos);
  r = {};
  r.solar_time = SolarTime{"yesterday", 48.0, 11.0};
  EXPECT_EQ(code_of([&] { api::settings_of(r, o, nullptr); }), ErrorCode::InvalidRequest);
  r = {};
  r.visibility_km = -3.0;
  EXPECT_NE(message_of([&] { api::settings_of(r, o, nullptr); }).find("visibility_km"), std::string::npos);
  EXPECT_EQ(code_of([] { CameraPose::look_at({1, 2, 3}, {1, 2, 3}); }), ErrorCode::InvalidRequest);
  EXPECT_EQ(code_of([] { CameraPose::look_at({0, 0, 0}, {0, 5, 0}); }), ErrorCode::InvalidRequest);
}

TEST(ApiRequest, SolarTimeAtNoonPutsTheSunHighInTheSouth) {
  EngineOptions o;
  FrameRequest r;
  r.solar_time = SolarTime{"2024-06-21T11:15:00Z", 48.14, 11.58};  // ~ solar noon in Munich
  const renderer::FrameSettings s = api::settings_of(r, o, nullptr);
  EXPECT_GT(s.sun_direction.y, 0.9f);     // elevation ~65 deg
  EXPECT_GT(s.sun_direction.z, 0.2f);     // south = +Z
  r.solar_time->north_offset_deg = 90.0;  // world -Z points east: the sun turns about +Y
  const renderer::FrameSettings t = api::settings_of(r, o, nullptr);
  EXPECT_NEAR(t.sun_direction.y, s.sun_direction.y, 1e-6);
  EXPECT_NE(t.sun_direction.x, s.sun_direction.x);
}

TEST(ApiRequest, SkyPathAndTableSizesReachTheRenderer) {
  FrameRequest r;
  EngineOptions o;
  EXPECT_EQ(api::settings_of(r, o, nullptr).sky_path, skyglass::SkyPath::Full);  // the default
  o.atmosphere.sky_path = SkyPath::Fast;
  o.atmosphere.sky_view_width = 96;
  o.atmosphere.sky_view_height = 54;
  o.atmosphere.froxels = {16, 16, 24};
  const renderer::FrameSettings s = api::settings_of(r, o, nullptr);
  EXPECT_EQ(s.sky_path, skyglass::SkyPath::Fast);
  EXPECT_EQ(s.fast_sky.sky_view_width, 96u);
  EXPECT_EQ(s.fast_sky.sky_view_height, 54u);
  EXPECT_EQ(s.fast_sky.froxels, glm::uvec3(16, 16, 24));
  o.atmosphere.sky_view_height = 55;  // a bad option, found wherever the options are read
  EXPECT_EQ(code_of([&] { api::settings_of(r, o, nullptr); }), ErrorCode::InvalidOptions);
  EXPECT_NE(message_of([&] { api::settings_of(r, o, nullptr); }).find("sky_view"), std::string::npos);
}

TEST(ApiRequest, EngineKnobsReachTheRenderConfig) {
  EngineOptions o;
  o.atmosphere.fast_luts = true;
  o.atmosphere.luts.orders = 2;
  o.atmosphere.luts.wavelengths = 6;
  o.atmosphere.sky_skipping = false;
  o.atmosphere.split_lighting = false;
  o.transparency_knobs = {{"list-depth", 32}, {"inferred-lighting-scale", 2}};
  o.checks.frustum_culling = false;
  const renderer::RenderConfig c = api::config_of(o);
  EXPECT_EQ(c.luts.orders, 2u);
  EXPECT_EQ(c.luts.wavelengths, 6u);
  EXPECT_EQ(c.luts.scattering, atmosphere::LutSettings::fast().scattering);  // the preset under the knobs
  EXPECT_EQ(c.luts.single_segments, atmosphere::LutSettings::fast().single_segments);
  EXPECT_FALSE(c.skip_hidden_sky);
  EXPECT_FALSE(c.split_lighting);
  EXPECT_EQ(c.transparency.knobs.at("list-depth"), 32.0);
  EXPECT_EQ(c.transparency.knobs.at("inferred-lighting-scale"), 2.0);
  EXPECT_FALSE(c.frustum_culling);
  EXPECT_TRUE(c.gbuffer_material_variants);
  o.atmosphere.luts.wavelengths = 7;
  EXPECT_EQ(code_of([&] { api::config_of(o); }), ErrorCode::InvalidOptions);
  EXPECT_NE(message_of([&] { api::config_of(o); }).find("wavelengths"), std::string::npos);
  o.atmosphere.luts.wavelengths.reset();
  o.transparency_knobs["inferred-lighting-scale"] = 3;  // a knob of another technique is still checked
  EXPECT_NE(message_of([&] { api::config_of(o); }).find("inferred-lighting-scale must be 1, 2 or 4, not 3"),
            std::string::npos);
  o.transparency_knobs["inferred-lighting-scale"] = 1;
  o.transparency_knobs["list-dpeth"] = 16;  // a misspelt knob names the real ones
  EXPECT_NE(message_of([&] { api::config_of(o); })
                .find("unknown transparency knob 'list-dpeth'; the knobs are "
                      "list-depth, list-rounds"),
            std::string::npos);
  o.transparency_knobs.erase("list-dpeth");
  o.atmosphere.ground_altitude_m = 2e8;
  EXPECT_NE(message_of([&] { api::config_of(o); }).find("ground_altitude_m"), std::string::npos);
  o.atmosphere.ground_altitude_m = 0.0;
  o.shadows.cascades = 5;
  EXPECT_NE(message_of([&] { api::config_of(o); }).find("shadows.cascades must be 1..4, not 5"), std::string::npos);
  o.shadows.cascades = 2;
  o.shadows.resolution = 100;
  EXPECT_NE(message_of([&] { api::config_of(o); }).find("shadows.resolution"), std::string::npos);
  o.shadows.resolution = 1024;
  o.shadows.max_distance_m = std::nan("");
  EXPECT_NE(message_of([&] { api::config_of(o); }).find("max_distance_m"), std::string::npos);
  o.shadows.max_distance_m = 60.0;
  o.shadows.enabled = true;
  const renderer::RenderConfig shadowed = api::config_of(o);
  EXPECT_TRUE(shadowed.shadows.enabled);
  EXPECT_EQ(shadowed.shadows.cascades, 2u);
  EXPECT_EQ(shadowed.shadows.resolution, 1024u);
  EXPECT_FLOAT_EQ(shadowed.shadows.max_distance_m, 60.0f);
}

TEST(ApiRequest, LutOptionsRoundTripEveryTableSetting) {
  const auto same = [](const atmosphere::LutSettings& a, const atmosphere::LutSettings& b) {
    return a.transmittance_width == b.transmittance_width && a.transmittance_height == b.transmittance_height &&
           a.irradiance_width == b.irradiance_width && a.irradiance_height == b.irradiance_height &&
           a.scattering == b.scattering && a.density == b.density && a.density_directions == b.density_directions &&
           a.single_segments == b.single_segments && a.multiple_segments == b.multiple_segments &&
           a.orders == b.orders && a.adaptive == b.adaptive && a.epsilon == b.epsilon && a.max_orders == b.max_orders &&
           a.fp32_scattering == b.fp32_scattering && a.wavelengths == b.wavelengths;
  };
  atmosphere::LutSettings odd = atmosphere::LutSettings::fast();
  odd.transmittance_width = 128;
  odd.irradiance_height = 8;
  odd.scattering = {16, 64, 16, 4};
  odd.fp32_scattering = true;
  odd.orders = 2;
  atmosphere::LutSettings adaptive;
  adaptive.adaptive = true;
  adaptive.epsilon = 0.003;
  adaptive.max_orders = 9;
  for (const atmosphere::LutSettings& s : {atmosphere::LutSettings{}, atmosphere::LutSettings::fast(), odd, adaptive}) {
    EXPECT_TRUE(same(api::lut_settings_of(false, api::lut_options_of(s)), s)) << atmosphere::describe(s);
    EXPECT_TRUE(same(api::lut_settings_of(true, api::lut_options_of(s)), s)) << atmosphere::describe(s);
  }
  LutOptions huge;
  huge.transmittance_size = std::array<uint32_t, 2>{8192, 64};
  EXPECT_EQ(code_of([&] { api::lut_settings_of(true, huge); }), ErrorCode::InvalidOptions);
}

TEST(ApiRequest, SunDirectionsFollowTheCompass) {
  const auto near = [](const Vec3& a, const Vec3& b) {
    return std::abs(a[0] - b[0]) < 1e-6 && std::abs(a[1] - b[1]) < 1e-6 && std::abs(a[2] - b[2]) < 1e-6;
  };
  EXPECT_TRUE(near(sun_direction(90.0, 123.0), Vec3{0, 1, 0}));
  EXPECT_TRUE(near(sun_direction(0.0, 0.0), Vec3{0, 0, -1}));                              // north is world -Z
  EXPECT_TRUE(near(sun_direction(0.0, 90.0), Vec3{1, 0, 0}));                              // east is +X
  const SunPosition noon = sun_position(SolarTime{"2024-06-21T11:15:00Z", 48.14, 11.58});  // Munich
  EXPECT_NEAR(noon.elevation_deg, 65.3, 0.5);
  EXPECT_NEAR(noon.azimuth_deg, 180.0, 5.0);
  EXPECT_TRUE(near(noon.direction, sun_direction(noon.elevation_deg, noon.azimuth_deg)));
  // The request's solar time and sun_position agree on the direction.
  FrameRequest r;
  r.solar_time = SolarTime{"2024-06-21T11:15:00Z", 48.14, 11.58};
  const glm::vec3 d = api::inputs_of(r, EngineOptions{}, nullptr).sun_direction;
  EXPECT_NEAR(d.y, noon.direction[1], 1e-6);
  EXPECT_EQ(code_of([] { sun_position(SolarTime{"noon", 0, 0}); }), ErrorCode::InvalidRequest);
}

TEST(ApiRequest, EveryTechniqueIsListedOnceAndItsNameRoundTrips) {
  const std::vector<Transparency> all = transparency_techniques();
  EXPECT_EQ(all.size(), 5u);  // forward, wboit, linked-list, reference, inferred
  for (size_t i = 0; i < all.size(); ++i) {
    const std::string name = transparency_name(all[i]);
    EXPECT_FALSE(name.empty());
    EXPECT_EQ(transparency_from_name(name), all[i]) << name;
    for (size_t j = 0; j < i; ++j) EXPECT_NE(all[i], all[j]) << name << " listed twice";
  }
  EXPECT_FALSE(transparency_from_name("bogus").has_value());
}

TEST(ApiHalf, MatchesTheCompilersConversion) {
#ifndef __FLT16_MAX__
  GTEST_SKIP() << "this compiler has no _Float16 (clang before 15 on x86-64) to compare with";
#else
  // Every fp32 bit pattern with a 16-bit stride through the range, plus edge cases.
  size_t checked = 0;
  for (uint64_t bits = 0; bits <= 0xffffffffull; bits += 0x10001ull) {
    const float f = std::bit_cast<float>(uint32_t(bits));
    const uint16_t ours = api::float_to_half(f);
    const uint16_t theirs = std::bit_cast<uint16_t>(static_cast<_Float16>(f));
    if (std::isnan(f)) {
      EXPECT_EQ(ours & 0x7c00u, 0x7c00u);
      EXPECT_NE(ours & 0x3ffu, 0u);
    } else {
      ASSERT_EQ(ours, theirs) << "fp32 bits 0x" << std::hex << bits;
    }
    ++checked;
  }
  EXPECT_GT(checked, 60000u);
  for (const float f : {0.0f, -0.0f, 1.0f, 65504.0f, 65519.99f, 65520.0f, 6.0e-8f, 2.98e-8f, 5.96e-8f,
                        std::numeric_limits<float>::infinity()})
    EXPECT_EQ(api::float_to_half(f), std::bit_cast<uint16_t>(static_cast<_Float16>(f))) << f;
#endif
}

}  // namespace
