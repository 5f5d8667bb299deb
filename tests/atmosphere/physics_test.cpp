// Physics checks of the atmosphere: phase functions integrate to 1, a uniform sky of
// radiance L gives pi L on a horizontal surface with the hemisphere rule of the
// indirect-irradiance shader, and for the default Earth each scattering order
// contributes less than the previous one (GPU, small fp32 tables read back).
// Transmittance in [0, 1] and monotonic along rays: transmittance_test.cpp
// (AtmosphereTransmittanceTest.IsInUnitRangeAndMonotonicAlongRays).
#include "tests/atmosphere/atmosphere_test_support.hpp"
#include "tests/atmosphere/cpu_reference.hpp"
#include "tests/atmosphere/table_coords.hpp"

#include <fstream>
#include <regex>
#include <sstream>

namespace skyglass::test {
namespace {

constexpr double k_pi = 3.14159265358979323846;

// The shaders' phase functions (shaders/atmosphere/lookups.glsl), restated in float.
float shader_rayleigh_phase(float nu) { return 3.0f / (16.0f * float(k_pi)) * (1.0f + nu * nu); }
float shader_mie_phase(float g, float nu) {
  const float k = 3.0f / (8.0f * float(k_pi)) * (1.0f - g * g) / (2.0f + g * g);
  const float t = std::max(1.0f + g * g - 2.0f * g * nu, 1e-8f);
  return k * (1.0f + nu * nu) / (t * std::sqrt(t));
}

// Integral over the sphere of a phase function of nu = cos(angle): 2 pi int_{-1}^{1} p(nu) dnu,
// composite Simpson on a grid graded towards nu = 1 (the forward peak).
template <class F>
double sphere_integral(F&& p) {
  const int n = 200000;  // even
  double sum = 0;
  // nu = 1 - 2 (1 - s)^4, s in [0, 1]: dnu = 8 (1 - s)^3 ds, dense at s -> 1 (nu -> 1).
  for (int i = 0; i <= n; ++i) {
    const double s = double(i) / n, u = 1 - s;
    const double nu = 1 - 2 * u * u * u * u, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    sum += w * double(p(nu)) * 8 * u * u * u;
  }
  return 2 * k_pi * sum / (3.0 * n);
}

TEST(AtmospherePhysics, PhaseFunctionsIntegrateToOne) {
  const double rayleigh_ref = sphere_integral([](double nu) { return ReferenceAtmosphere::rayleigh_phase(nu); });
  const double rayleigh_shader = sphere_integral([](double nu) { return shader_rayleigh_phase(float(nu)); });
  std::printf("rayleigh: reference %.7f shader-rule %.7f\n", rayleigh_ref, rayleigh_shader);
  EXPECT_NEAR(rayleigh_ref, 1.0, 1e-3);
  EXPECT_NEAR(rayleigh_shader, 1.0, 1e-3);
  for (double g : {-0.5, 0.0, 0.5, 0.76, 0.8, 0.9, 0.95}) {
    atmo::AtmosphereParameters p = atmo::earth();
    p.mie_g = g;
    const ReferenceAtmosphere ref(p, -0.2);
    const double mie_ref = sphere_integral([&](double nu) { return ref.mie_phase(nu); });
    const double mie_shader = sphere_integral([&](double nu) { return shader_mie_phase(float(g), float(nu)); });
    std::printf("cornette-shanks g=%5.2f: reference %.7f shader-rule %.7f\n", g, mie_ref, mie_shader);
    EXPECT_NEAR(mie_ref, 1.0, 1e-3) << "g " << g;
    EXPECT_NEAR(mie_shader, 1.0, 1e-3) << "g " << g;
  }
}

std::string read_text(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The indirect-irradiance shader's hemisphere rule (midpoint in theta and phi, its
// own sample counts read from the shader source), applied to a uniform sky L.
TEST(AtmospherePhysics, UniformSkyGivesPiLOnHorizontalGround) {
  const std::string src = read_text(std::string(SKYGLASS_SHADER_SOURCE_DIR) + "/atmosphere/atmosphere_indirect_irradiance.comp");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(src, m, std::regex(R"(k_theta\s*=\s*(\d+)u\s*,\s*k_phi\s*=\s*(\d+)u)")))
      << "sample counts not found in atmosphere_indirect_irradiance.comp";
  const uint32_t k_theta = uint32_t(std::stoul(m[1])), k_phi = uint32_t(std::stoul(m[2]));
  const float L = 0.37f;
  const float d_theta = 0.5f * float(k_pi) / float(k_theta), d_phi = 2.0f * float(k_pi) / float(k_phi);
  float e = 0;
  for (uint32_t l = 0; l < k_theta; ++l) {
    const float theta = (float(l) + 0.5f) * d_theta, cos_t = std::cos(theta), sin_t = std::sin(theta);
    for (uint32_t j = 0; j < k_phi; ++j) e += L * cos_t * sin_t;
  }
  e *= d_theta * d_phi;
  const double rel = std::abs(double(e) / (k_pi * L) - 1.0);
  std::printf("hemisphere rule %u x %u: E = %.6f, pi L = %.6f, relative error %.3e\n", k_theta, k_phi, double(e),
              k_pi * L, rel);
  EXPECT_LT(rel, 0.01);
}

class AtmosphereOrdersTest : public AtmosphereGpuTest {};

atmo::LutSettings order_settings(uint32_t orders) {
  atmo::LutSettings s = small_lut_settings(orders);
  s.fp32_scattering = true;  // differences of accumulations: fp16 would round the higher orders away
  return s;
}

// Tables of N = 1..4 orders; the contribution of order k is the difference of
// successive accumulations. Scattering: radiance summed over every texel (order 1
// = S_R P_R + S_M P_M, order k >= 2 = delta of the combined table x P_R, as it is
// stored divided by the Rayleigh phase). Sky irradiance: summed over texels.
TEST_F(AtmosphereOrdersTest, EachOrderContributesLessThanThePrevious) {
  const atmo::AtmosphereParameters p = atmo::earth();
  const int max_orders = 4;
  std::vector<pa::HostLuts> t;
  pa::RunRequest request;
  request.read_tables = true;
  for (int n = 1; n <= max_orders; ++n) t.push_back(*run(p, order_settings(uint32_t(n)), request).tables);

  const atmo::ScatteringSize z = order_settings(1).scattering;
  const TableGeometry geo{p.bottom_radius_m / 1000, p.top_radius_m / 1000, atmo::resolved_mu_s_min(p, true)};
  const ReferenceAtmosphere ref(p, geo.mu_s_min);
  std::vector<std::array<double, 3>> radiance(size_t(max_orders), {0, 0, 0}), irradiance(size_t(max_orders), {0, 0, 0});
  std::vector<size_t> texel_decreasing(size_t(max_orders), 0);
  size_t texels = 0;
  for (uint32_t zr = 0; zr < z.r; ++zr)
    for (uint32_t y = 0; y < z.mu; ++y)
      for (uint32_t x = 0; x < z.nu * z.mu_s; ++x) {
        double r, mu, mu_s, nu;
        bool ground;
        geo.scattering_texel(x, y, zr, z.r, z.mu, z.mu_s, z.nu, r, mu, mu_s, nu, ground);
        const size_t i = ((size_t(zr) * z.mu + y) * z.nu * z.mu_s + x) * 4;
        const double mie_factor = geo.mie_density_factor(r, mu, ground, p.mie_scale_height_m / 1000);
        ++texels;
        double prev_lum = 0;
        for (int k = 1; k <= max_orders; ++k) {
          double lum = 0;
          for (int c = 0; c < 3; ++c) {
            const double s_k = t[size_t(k - 1)].scattering.rgba[i + size_t(c)];
            double l;
            if (k == 1)
              l = s_k * ReferenceAtmosphere::rayleigh_phase(nu) +
                  t[0].single_mie.rgba[i + size_t(c)] * mie_factor * ref.mie_phase(nu);
            else
              l = (s_k - t[size_t(k - 2)].scattering.rgba[i + size_t(c)]) * ReferenceAtmosphere::rayleigh_phase(nu);
            l *= geo.ray_length_scale(r, mu, ground);  // texels hold radiance / ray_length_scale
            radiance[size_t(k - 1)][size_t(c)] += l;
            lum += l;
          }
          if (k > 1 && lum <= prev_lum) ++texel_decreasing[size_t(k - 1)];
          prev_lum = lum;
        }
      }
  const size_t irr_texels = t[0].irradiance.rgba.size() / 4;
  for (size_t i = 0; i < irr_texels; ++i)
    for (int k = 1; k < max_orders; ++k)  // sky irradiance of order k: table(N = k + 1) - table(N = k)
      for (int c = 0; c < 3; ++c)
        irradiance[size_t(k - 1)][size_t(c)] +=
            double(t[size_t(k)].irradiance.rgba[4 * i + size_t(c)]) - t[size_t(k - 1)].irradiance.rgba[4 * i + size_t(c)];

  for (int k = 1; k <= max_orders; ++k) {
    const auto& l = radiance[size_t(k - 1)];
    std::printf("order %d: radiance sum over %zu texels (%.4e, %.4e, %.4e)", k, texels, l[0], l[1], l[2]);
    if (k > 1)
      std::printf(", texels below order %d: %.1f %%", k - 1, 100.0 * double(texel_decreasing[size_t(k - 1)]) / double(texels));
    if (k < max_orders)
      std::printf("; sky irradiance sum (%.4e, %.4e, %.4e)", irradiance[size_t(k - 1)][0], irradiance[size_t(k - 1)][1],
                  irradiance[size_t(k - 1)][2]);
    std::printf("\n");
  }
  for (int k = 2; k <= max_orders; ++k)
    for (int c = 0; c < 3; ++c) {
      EXPECT_GT(radiance[size_t(k - 1)][size_t(c)], 0.0) << "order " << k << " channel " << c;
      EXPECT_LT(radiance[size_t(k - 1)][size_t(c)], radiance[size_t(k - 2)][size_t(c)]) << "order " << k << " channel " << c;
      if (k < max_orders) {
        EXPECT_GT(irradiance[size_t(k - 1)][size_t(c)], 0.0) << "order " << k << " channel " << c;
        EXPECT_LT(irradiance[size_t(k - 1)][size_t(c)], irradiance[size_t(k - 2)][size_t(c)])
            << "order " << k << " channel " << c;
      }
    }
}

}  // namespace
}  // namespace skyglass::test
