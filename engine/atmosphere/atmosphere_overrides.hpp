#pragma once
// Named atmosphere overrides, as scene files carry them ("atmosphere": {name: number}):
// scales of the default coefficients and a few direct values, so a scene can say
// "twice the haze" or "snow-covered ground" without restating the whole model.
#include "engine/atmosphere/atmosphere_parameters.hpp"

#include <map>
#include <string>
#include <vector>

namespace skyglass::atmosphere {

/// The accepted names, with what each one does (for errors and docs):
///   rayleigh_scattering_scale, mie_scattering_scale (scattering and extinction together),
///   absorption_scale (ozone), ground_albedo (grey), mie_g, rayleigh_scale_height_m,
///   mie_scale_height_m, solar_irradiance_scale, sun_angular_radius.
const std::vector<std::string>& override_names();

/// Applies `overrides` to `base` and validates the result. Throws
/// std::invalid_argument naming an unknown override (and listing the known ones)
/// or the invalid resulting field.
AtmosphereParameters apply_overrides(AtmosphereParameters base, const std::map<std::string, double>& overrides);

}  // namespace skyglass::atmosphere
