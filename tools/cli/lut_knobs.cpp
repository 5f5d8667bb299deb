#include "tools/cli/lut_knobs.hpp"

namespace skyglass::cli {

atmosphere::LutSettings apply_lut_knobs(const Options& o, atmosphere::LutSettings s) {
  const auto size4 = [](const std::array<uint32_t, 4>& v) { return atmosphere::ScatteringSize{v[0], v[1], v[2], v[3]}; };
  if (o.lut_preset == "fast") s = atmosphere::LutSettings::fast();  // the knobs below refine the preset
  if (o.orders) s.orders = *o.orders;
  if (o.adaptive_epsilon) {
    s.adaptive = true;
    s.epsilon = *o.adaptive_epsilon;
  }
  if (o.max_orders) s.max_orders = *o.max_orders;
  if (o.fp32_luts) s.fp32_scattering = true;
  if (o.scattering_size) s.scattering = size4(*o.scattering_size);
  if (o.density_size) s.density = size4(*o.density_size);
  if (o.density_directions) s.density_directions = *o.density_directions;
  if (o.wavelengths) s.wavelengths = *o.wavelengths;
  if (o.segments) {
    s.single_segments = (*o.segments)[0];
    s.multiple_segments = (*o.segments)[1];
  }
  return s;
}

}  // namespace skyglass::cli
