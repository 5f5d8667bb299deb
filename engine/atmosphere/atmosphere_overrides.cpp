#include "engine/atmosphere/atmosphere_overrides.hpp"

#include <functional>
#include <stdexcept>

namespace skyglass::atmosphere {
namespace {

using Setter = std::function<void(AtmosphereParameters&, double)>;

void scale(Rgb& v, double s) {
  for (double& c : v) c *= s;
}

const std::map<std::string, Setter>& setters() {
  static const std::map<std::string, Setter> table{
      {"rayleigh_scattering_scale", [](AtmosphereParameters& p, double v) { scale(p.rayleigh_scattering, v); }},
      {"mie_scattering_scale",
       [](AtmosphereParameters& p, double v) {
         scale(p.mie_scattering, v);
         scale(p.mie_extinction, v);
       }},
      {"absorption_scale", [](AtmosphereParameters& p, double v) { scale(p.absorption_extinction, v); }},
      {"ground_albedo", [](AtmosphereParameters& p, double v) { p.ground_albedo = {v, v, v}; }},
      {"mie_g", [](AtmosphereParameters& p, double v) { p.mie_g = v; }},
      {"rayleigh_scale_height_m", [](AtmosphereParameters& p, double v) { p.rayleigh_scale_height_m = v; }},
      {"mie_scale_height_m", [](AtmosphereParameters& p, double v) { p.mie_scale_height_m = v; }},
      {"solar_irradiance_scale", [](AtmosphereParameters& p, double v) { scale(p.solar_irradiance, v); }},
      {"sun_angular_radius", [](AtmosphereParameters& p, double v) { p.sun_angular_radius = v; }},
  };
  return table;
}

}  // namespace

const std::vector<std::string>& override_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [name, setter] : setters()) n.push_back(name);
    return n;
  }();
  return names;
}

AtmosphereParameters apply_overrides(AtmosphereParameters p, const std::map<std::string, double>& overrides) {
  for (const auto& [name, value] : overrides) {
    const auto it = setters().find(name);
    if (it == setters().end()) {
      std::string known;
      for (const std::string& n : override_names()) known += (known.empty() ? "" : ", ") + n;
      throw std::invalid_argument("unknown atmosphere override '" + name + "' (known: " + known + ")");
    }
    it->second(p, value);
  }
  validate(p);
  return p;
}

}  // namespace skyglass::atmosphere
