#include "engine/atmosphere/cache_keys.hpp"

#include <cstring>

namespace skyglass::atmosphere {

Hasher& Hasher::add(uint64_t v) {
  for (int i = 0; i < 8; ++i) {
    h_ ^= (v >> (8 * i)) & 0xffu;
    h_ *= 0x100000001b3ull;
  }
  return *this;
}

Hasher& Hasher::add(double v) {
  if (v == 0.0) v = 0.0;  // fold -0.0 into +0.0
  uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  return add(bits);
}

Hasher& Hasher::add(const Rgb& v) { return add(v[0]).add(v[1]).add(v[2]); }

uint64_t CacheKeys::for_order(uint64_t base, uint32_t order, uint32_t step) const {
  return Hasher().add(base).add(uint64_t(order)).add(uint64_t(step)).value();
}

CacheKeys cache_keys(const AtmosphereParameters& p, const LutSettings& s) {
  CacheKeys k;
  // Transmittance: geometry and every extinction profile (Rayleigh scattering is
  // its extinction, as it does not absorb).
  k.transmittance = Hasher()
                        .add(uint64_t(1))
                        .add(p.bottom_radius_m)
                        .add(p.top_radius_m)
                        .add(p.rayleigh_scattering)
                        .add(p.rayleigh_scale_height_m)
                        .add(p.mie_extinction)
                        .add(p.mie_scale_height_m)
                        .add(p.absorption_extinction)
                        .add(p.absorption_bottom_m)
                        .add(p.absorption_peak_m)
                        .add(p.absorption_top_m)
                        .add(uint64_t(s.transmittance_width))
                        .add(uint64_t(s.transmittance_height))
                        .value();
  k.direct_irradiance = Hasher()
                            .add(k.transmittance)
                            .add(p.solar_irradiance)
                            .add(p.sun_angular_radius)
                            .add(uint64_t(s.irradiance_width))
                            .add(uint64_t(s.irradiance_height))
                            .value();
  const ScatteringSize& z = s.scattering;
  k.single_scattering = Hasher()
                            .add(k.transmittance)
                            .add(p.solar_irradiance)
                            .add(p.sun_angular_radius)
                            .add(p.mie_scattering)
                            .add(resolved_mu_s_min(p, s.fp32_scattering))
                            .add(uint64_t(z.r))
                            .add(uint64_t(z.mu))
                            .add(uint64_t(z.mu_s))
                            .add(uint64_t(z.nu))
                            .add(uint64_t(s.fp32_scattering))
                            .add(uint64_t(s.single_segments))
                            // The output tables are the bands' projection when wavelengths > 3.
                            .add(uint64_t(s.wavelengths))
                            .value();
  const ScatteringSize d = resolved_density_size(s);
  Hasher m;
  m.add(k.single_scattering)
      .add(k.direct_irradiance)
      .add(p.mie_g)
      .add(p.ground_albedo)
      .add(uint64_t(d.r))
      .add(uint64_t(d.mu))
      .add(uint64_t(d.mu_s))
      .add(uint64_t(d.nu))
      .add(uint64_t(s.density_directions))
      .add(uint64_t(s.multiple_segments));
  // Accumulating nodes must rerun from order 2 when the number of orders drops
  // (the tables would otherwise keep the higher orders of the last run).
  if (s.adaptive)
    m.add(uint64_t(0xada)).add(s.epsilon).add(uint64_t(s.max_orders));
  else
    m.add(uint64_t(s.orders));
  k.multiple_base = m.value();
  return k;
}

}  // namespace skyglass::atmosphere
