// Diagnostic executable, not a test (prints figures, asserts nothing): how much of
// the single-scattering error between texels is the tables' interpolation itself.
// It rebuilds what the GPU lookup does in double precision, with the CPU
// integrator's exact values at the texel centres: the 16 neighbours of each query
// in (r, mu, mu_s, nu), encoded as the tables encode them (S / s(d); sky rows as
// logarithms; single Mie's sky rows also divided by the Mie density at the ray's
// lowest point), blended quadrilinearly, decoded. What remains against the
// integrator at the query is the parameterization's error, free of fp16, of the
// GPU's quadrature and of its filter precision. Same 1,500 queries, regions and
// floor (1e-3 of each channel's maximum) as AtmosphereSingleScatteringTest, sun up.
//
// Options (docs/atmosphere-luts.md, "Accuracy of single scattering between texels"):
//   --size R,MU,MU_S,NU      table size (default 32,128,32,8)
//   --no-mie-density         store single Mie's sky rows as plain S / s(d)
//   --ground-sun-factor      also divide ground rows by the sun's transmittance at
//                            the viewer (an experiment; not what the tables do)
//   --max-altitude KM        only queries up to this altitude
//   --ground-encoding E      how ground rows are stored: linear (what the tables
//                            do), log, or root:K (the K-th root, decoded as the
//                            K-th power); an experiment
//   --nu-mapping M           nu slices: cosine ((nu + 1) / 2, what the tables do),
//                            azimuth-cosine (the cosine of the view-sun azimuth:
//                            every slice inside the nu range that mu and mu_s
//                            allow) or azimuth (that azimuth, linearly); an
//                            experiment
//   --worst N                also list the N largest errors, with their query
//   --queries N              draw N queries instead of the test's 1,500 (the
//                            same generator: the first 1,500 are the test's)
#include "engine/atmosphere/atmosphere_parameters.hpp"
#include "tests/atmosphere/between_texel_queries.hpp"
#include "tests/atmosphere/cpu_reference.hpp"
#include "tests/atmosphere/table_coords.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

namespace skyglass::test {
namespace {

enum class NuMapping { Cosine, AzimuthCosine, Azimuth };

struct Options {
  int nr = 32, nmu = 128, nmus = 32, nnu = 8;
  bool mie_density = true, ground_sun_factor = false;
  double max_altitude_km = 1e9;
  double ground_root = 1;  // ground rows store v^(1 / ground_root); 0: log v
  NuMapping nu_mapping = NuMapping::Cosine;
  int worst = 0;
  int queries = 1500;
};

// nu = mu mu_s + spread cos(azimuth): the nu range a (mu, mu_s) allows.
double nu_spread(double mu, double mu_s) { return std::sqrt(std::max((1 - mu * mu) * (1 - mu_s * mu_s), 0.0)); }

// The unit coordinate of nu along the nu axis, and back.
double unit_from_nu(NuMapping m, double nu, double mu, double mu_s) {
  if (m == NuMapping::Cosine) return (nu + 1) / 2;
  const double spread = nu_spread(mu, mu_s);
  const double c = spread < 1e-12 ? 0.0 : std::clamp((nu - mu * mu_s) / spread, -1.0, 1.0);
  return m == NuMapping::AzimuthCosine ? (c + 1) / 2 : 1 - std::acos(c) / M_PI;
}
// (Cosine, the tables' own mapping, comes from TableGeometry::scattering_texel.)
double nu_from_unit(NuMapping m, double x, double mu, double mu_s) {
  const double c = m == NuMapping::AzimuthCosine ? 2 * x - 1 : std::cos(M_PI * (1 - x));
  return mu * mu_s + nu_spread(mu, mu_s) * c;
}

using Query = ScatteringQuery;

using Key = std::array<int, 4>;  // texel indices r, mu, mu_s, nu

class Probe {
 public:
  Probe(const ReferenceAtmosphere& ref, const Options& o)
      : ref_(ref), o_(o), geo_{ref.bottom(), ref.top(), ref.mu_s_min()}, h_m_(atmosphere::earth().mie_scale_height_m / 1000) {}

  // Continuous texel indices of a query (parameterization.glsl, scattering_uvwz).
  std::array<double, 4> indices(const Query& q) const {
    const double rho = std::sqrt(std::max(q.r * q.r - geo_.bottom * geo_.bottom, 0.0));
    const int half = o_.nmu / 2;
    double f_mu;
    if (q.ground) {
      const double d = ref_.distance_to_bottom(q.r, q.mu), d_min = q.r - geo_.bottom;
      const double x = rho == d_min ? 0.0 : std::clamp((d - d_min) / (rho - d_min), 0.0, 1.0);
      f_mu = (half - 1) * (1 - x);
    } else {
      const double d = geo_.distance_to_top(q.r, q.mu), d_min = geo_.top - q.r, d_max = rho + geo_.H();
      f_mu = half + std::clamp((d - d_min) / (d_max - d_min), 0.0, 1.0) * (half - 1);
    }
    const double d_min = geo_.top - geo_.bottom, d_max = geo_.H();
    const double A = (geo_.distance_to_top(geo_.bottom, geo_.mu_s_min) - d_min) / (d_max - d_min);
    const double a = (geo_.distance_to_top(geo_.bottom, q.mu_s) - d_min) / (d_max - d_min);
    return {rho / geo_.H() * (o_.nr - 1), f_mu, std::max(1 - a / A, 0.0) / (1 + a) * (o_.nmus - 1),
            unit_from_nu(o_.nu_mapping, q.nu, q.mu, q.mu_s) * (o_.nnu - 1)};
  }

  // The lower corner of the blend: the mu half of the query's ray family only.
  Key base(const Query& q, const std::array<double, 4>& f) const {
    const int half = o_.nmu / 2;
    const int mu = q.ground ? std::clamp(int(f[1]), 0, half - 2) : std::clamp(int(f[1]), half, o_.nmu - 2);
    return {std::min(int(f[0]), o_.nr - 2), mu, std::min(int(f[2]), o_.nmus - 2), std::min(int(f[3]), o_.nnu - 2)};
  }

  Query texel(const Key& k) const {
    Query c;
    geo_.scattering_texel(uint32_t(k[3] * o_.nmus + k[2]), uint32_t(k[1]), uint32_t(k[0]), o_.nr, o_.nmu, o_.nmus,
                          o_.nnu, c.r, c.mu, c.mu_s, c.nu, c.ground);
    if (o_.nu_mapping != NuMapping::Cosine) c.nu = nu_from_unit(o_.nu_mapping, double(k[3]) / (o_.nnu - 1), c.mu, c.mu_s);
    return c;
  }

  // What a table value is divided by besides S itself, as log terms added to log S
  // (sky rows) or factors (ground rows): [0..2] Rayleigh, [3..5] Mie.
  void offsets(const Query& q, double out[6]) const {
    for (int k = 0; k < 6; ++k) out[k] = 0;
    if (!q.ground) {
      if (!o_.mie_density) return;
      const double h = q.mu >= 0 ? q.r - ref_.bottom() : q.r * std::sqrt(1 - q.mu * q.mu) - ref_.bottom();
      for (int c = 0; c < 3; ++c) out[3 + c] = std::max(h, 0.0) / h_m_;
      return;
    }
    if (!o_.ground_sun_factor) return;
    // The sun's optical depth at the viewer, the sun held at the viewer's horizon below it.
    const Spectrum od = ref_.optical_depth_to_top(q.r, std::max(q.mu_s, ref_.horizon_mu(q.r)), 64);
    for (int c = 0; c < 3; ++c) out[c] = out[3 + c] = od.v[c];
  }

  double length_scale(const Query& q) const { return geo_.ray_length_scale(q.r, q.mu, q.ground); }

  std::array<double, 6> encoded(Query c) const {
    // Zero-length rays (ground slice looking down, top slice looking up) hold a
    // limit on the GPU; here a ray a metre long stands in for it.
    if (length_scale(c) < 1e-7) {
      c.r = c.ground ? ref_.bottom() + 1e-3 : std::min(c.r, ref_.top() - 1e-3);
      c.ground = ref_.hits_ground(c.r, c.mu);
    }
    Spectrum ray, mie;
    ref_.single_scattering(c.r, c.mu, c.mu_s, c.nu, c.ground, ray, mie, 64);
    double off[6];
    offsets(c, off);
    const double s = length_scale(c);
    std::array<double, 6> e{};
    for (int k = 0; k < 3; ++k) {
      const double v[2] = {ray.v[k] / s, mie.v[k] / s};
      for (int t = 0; t < 2; ++t)
        e[3 * t + k] = c.ground ? encode_ground(v[t] * std::exp(off[3 * t + k]))
                                : std::max(std::log(std::max(v[t], 1e-300)), -80.0) + off[3 * t + k];
    }
    return e;
  }

  void decode(const Query& q, const double blended[6], double ray[3], double mie[3]) const {
    double off[6];
    offsets(q, off);
    const double s = length_scale(q);
    for (int k = 0; k < 3; ++k) {
      ray[k] = s * (q.ground ? decode_ground(blended[k]) * std::exp(-off[k]) : std::exp(blended[k] - off[k]));
      mie[k] = s * (q.ground ? decode_ground(blended[3 + k]) * std::exp(-off[3 + k]) : std::exp(blended[3 + k] - off[3 + k]));
    }
  }

 private:
  double encode_ground(double v) const {
    if (o_.ground_root == 0) return std::max(std::log(std::max(v, 1e-300)), -80.0);
    return std::pow(std::max(v, 0.0), 1 / o_.ground_root);
  }
  double decode_ground(double b) const {
    return o_.ground_root == 0 ? std::exp(b) : std::pow(std::max(b, 0.0), o_.ground_root);
  }

  const ReferenceAtmosphere& ref_;
  Options o_;
  TableGeometry geo_;
  double h_m_;
};

template <class F>
void in_parallel(size_t n, F&& f) {
  std::vector<std::thread> threads;
  const unsigned workers = std::max(1u, std::thread::hardware_concurrency());
  for (unsigned t = 0; t < workers; ++t)
    threads.emplace_back([&, t] {
      for (size_t i = t; i < n; i += workers) f(i);
    });
  for (auto& t : threads) t.join();
}

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--size" && i + 1 < argc) {
      if (std::sscanf(argv[++i], "%d,%d,%d,%d", &o.nr, &o.nmu, &o.nmus, &o.nnu) != 4 || o.nr < 2 || o.nmu < 4 ||
          o.nmu % 2 || o.nmus < 2 || o.nnu < 2)
        return false;
    } else if (a == "--no-mie-density") {
      o.mie_density = false;
    } else if (a == "--ground-sun-factor") {
      o.ground_sun_factor = true;
    } else if (a == "--max-altitude" && i + 1 < argc) {
      o.max_altitude_km = std::atof(argv[++i]);
    } else if (a == "--ground-encoding" && i + 1 < argc) {
      const std::string e = argv[++i];
      if (e == "linear") {
        o.ground_root = 1;
      } else if (e == "log") {
        o.ground_root = 0;
      } else if (e.rfind("root:", 0) == 0 && std::atof(e.c_str() + 5) >= 1) {
        o.ground_root = std::atof(e.c_str() + 5);
      } else {
        return false;
      }
    } else if (a == "--nu-mapping" && i + 1 < argc) {
      const std::string m = argv[++i];
      if (m == "cosine") {
        o.nu_mapping = NuMapping::Cosine;
      } else if (m == "azimuth-cosine") {
        o.nu_mapping = NuMapping::AzimuthCosine;
      } else if (m == "azimuth") {
        o.nu_mapping = NuMapping::Azimuth;
      } else {
        return false;
      }
    } else if (a == "--worst" && i + 1 < argc) {
      o.worst = std::max(0, std::atoi(argv[++i]));
    } else if (a == "--queries" && i + 1 < argc) {
      o.queries = std::atoi(argv[++i]);
      if (o.queries < 1) return false;
    } else {
      return false;
    }
  }
  return true;
}

int run(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) {
    std::fprintf(stderr,
                 "usage: interpolation_probe [--size R,MU,MU_S,NU] [--no-mie-density] [--ground-sun-factor] "
                 "[--max-altitude KM] [--ground-encoding linear|log|root:K] [--nu-mapping cosine|azimuth-cosine|azimuth] "
                 "[--worst N] [--queries N]\n");
    return 2;
  }
  const atmosphere::AtmosphereParameters p = atmosphere::earth();
  const ReferenceAtmosphere ref(p, atmosphere::resolved_mu_s_min(p, false));
  const Probe probe(ref, o);

  // The single-scattering test's queries (or more from the same generator), sun up only.
  std::vector<Query> qs;
  for (const Query& q : between_texel_queries(ref, o.queries))
    if (q.mu_s >= 0 && q.r - ref.bottom() <= o.max_altitude_km) qs.push_back(q);
  if (qs.empty()) {
    std::fprintf(stderr, "interpolation_probe: no query below --max-altitude\n");
    return 2;
  }

  // Every texel any query blends, evaluated once.
  std::vector<std::array<double, 4>> f(qs.size());
  std::vector<Key> keys;
  for (size_t i = 0; i < qs.size(); ++i) {
    f[i] = probe.indices(qs[i]);
    const Key b = probe.base(qs[i], f[i]);
    for (int c = 0; c < 16; ++c) keys.push_back({b[0] + (c & 1), b[1] + (c >> 1 & 1), b[2] + (c >> 2 & 1), b[3] + (c >> 3 & 1)});
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  std::vector<std::array<double, 6>> values(keys.size());
  in_parallel(keys.size(), [&](size_t k) { values[k] = probe.encoded(probe.texel(keys[k])); });
  std::vector<Spectrum> exact_r(qs.size()), exact_m(qs.size());
  in_parallel(qs.size(), [&](size_t i) {
    ref.single_scattering(qs[i].r, qs[i].mu, qs[i].mu_s, qs[i].nu, qs[i].ground, exact_r[i], exact_m[i], 64);
  });

  double floor_r[3] = {0, 0, 0}, floor_m[3] = {0, 0, 0};
  for (size_t i = 0; i < qs.size(); ++i)
    for (int c = 0; c < 3; ++c)
      floor_r[c] = std::max(floor_r[c], 1e-3 * exact_r[i].v[c]), floor_m[c] = std::max(floor_m[c], 1e-3 * exact_m[i].v[c]);
  std::vector<double> errors[2][2];  // [rayleigh|mie][far|near horizon]
  struct Worst {
    double error, of_max;  // of_max: the exact value over its channel's largest
    size_t query;
    int quantity, channel;
    bool near;
  };
  std::vector<Worst> worst;
  for (size_t i = 0; i < qs.size(); ++i) {
    const Key b = probe.base(qs[i], f[i]);
    double w[4];
    for (int a = 0; a < 4; ++a) w[a] = std::clamp(f[i][size_t(a)] - b[size_t(a)], 0.0, 1.0);
    double blended[6] = {0, 0, 0, 0, 0, 0};
    for (int c = 0; c < 16; ++c) {
      double weight = 1;
      for (int a = 0; a < 4; ++a) weight *= (c >> a & 1) ? w[a] : 1 - w[a];
      const Key k{b[0] + (c & 1), b[1] + (c >> 1 & 1), b[2] + (c >> 2 & 1), b[3] + (c >> 3 & 1)};
      const auto& v = values[size_t(std::lower_bound(keys.begin(), keys.end(), k) - keys.begin())];
      for (int j = 0; j < 6; ++j) blended[j] += weight * v[size_t(j)];
    }
    double ray[3], mie[3];
    probe.decode(qs[i], blended, ray, mie);
    const bool near = near_horizon(ref, qs[i]);
    for (int c = 0; c < 3; ++c) {
      errors[0][near].push_back(std::abs(ray[c] - exact_r[i].v[c]) / std::max(exact_r[i].v[c], floor_r[c]));
      errors[1][near].push_back(std::abs(mie[c] - exact_m[i].v[c]) / std::max(exact_m[i].v[c], floor_m[c]));
      worst.push_back({errors[0][near].back(), exact_r[i].v[c] / (1e3 * floor_r[c]), i, 0, c, near});
      worst.push_back({errors[1][near].back(), exact_m[i].v[c] / (1e3 * floor_m[c]), i, 1, c, near});
    }
  }
  const char* mappings[] = {"cosine", "azimuth-cosine", "azimuth"};
  char ground_rows[32] = "linear";
  if (o.ground_root == 0) std::snprintf(ground_rows, sizeof ground_rows, "log");
  if (o.ground_root > 1) std::snprintf(ground_rows, sizeof ground_rows, "root %g", o.ground_root);
  std::printf(
      "table %d x %d x %d x %d, Mie density offset %s, ground sun factor %s, ground rows %s, nu mapping %s, %zu "
      "queries (sun up)\n",
      o.nr, o.nmu, o.nmus, o.nnu, o.mie_density ? "on" : "off", o.ground_sun_factor ? "on" : "off",
      ground_rows, mappings[int(o.nu_mapping)], qs.size());
  const char* names[2][2] = {{"Rayleigh, > 2 deg from horizon", "Rayleigh, < 2 deg"},
                             {"Mie, > 2 deg from horizon", "Mie, < 2 deg"}};
  for (int t = 0; t < 2; ++t)
    for (int h = 0; h < 2; ++h) {
      std::vector<double>& e = errors[t][h];
      if (e.empty()) continue;
      std::sort(e.begin(), e.end());
      double mean = 0;
      for (double x : e) mean += x;
      const size_t p99 = std::min(e.size() - 1, size_t(std::ceil(0.99 * double(e.size()))) - 1);
      std::printf("  %-32s n=%-5zu max %.3e  p99 %.3e  mean %.3e\n", names[t][h], e.size(), e.back(), e[p99],
                  mean / double(e.size()));
    }
  const size_t listed = std::min(worst.size(), size_t(o.worst));
  std::partial_sort(worst.begin(), worst.begin() + std::ptrdiff_t(listed), worst.end(),
                    [](const Worst& a, const Worst& b) { return a.error > b.error; });
  if (listed > 0)
    std::printf("largest errors (of max: the exact value over its channel's largest; angles in degrees):\n");
  for (size_t k = 0; k < listed; ++k) {
    const Worst& w = worst[k];
    const Query& q = qs[w.query];
    const double horizon = std::acos(ref.horizon_mu(q.r)) * 180 / M_PI;
    std::printf("  %-8s %s ch%d  error %.3e  of max %.1e  %s ray  altitude %7.3f km  view zenith %7.3f (horizon %7.3f)  "
                "sun zenith %6.3f  nu %+.4f\n",
                w.quantity ? "Mie" : "Rayleigh", w.near ? "< 2 deg" : "> 2 deg", w.channel, w.error, w.of_max,
                q.ground ? "ground" : "sky", q.r - ref.bottom(), std::acos(std::clamp(q.mu, -1.0, 1.0)) * 180 / M_PI,
                horizon, std::acos(std::clamp(q.mu_s, -1.0, 1.0)) * 180 / M_PI, q.nu);
  }
  return 0;
}

}  // namespace
}  // namespace skyglass::test

int main(int argc, char** argv) { return skyglass::test::run(argc, argv); }
