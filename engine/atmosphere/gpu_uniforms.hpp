#pragma once
// From SI parameters and knobs to the GPU's AtmosphereUniforms (km, km^-1), and
// the spectral-radiance-to-luminance weights of the three channels.
#include "engine/atmosphere/atmosphere_parameters.hpp"
#include "engine/atmosphere/lut_settings.hpp"
#include "shaders/shared/atmosphere_types.hpp"

namespace skyglass::atmosphere {

/// cd m^-2 per (W m^-2 sr^-1 nm^-1) for each channel: 683 lm/W times the integral
/// of the CIE 1931 photopic curve (Wyman-Sloan-Shirley 2013 fit, 360-830 nm)
/// against the hat function of that channel, i.e. the spectrum between the
/// three samples is taken as piecewise linear and constant beyond them.
Rgb radiance_to_luminance(const Rgb& wavelengths_nm = k_default_wavelengths_nm);

/// Validates both (std::invalid_argument naming the field) and converts.
gpu::AtmosphereUniforms make_uniforms(const AtmosphereParameters& p, const LutSettings& s);

}  // namespace skyglass::atmosphere
