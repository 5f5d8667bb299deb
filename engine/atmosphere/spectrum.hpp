#pragma once
// More than three wavelengths (LutSettings::wavelengths > 3): the precomputation
// runs once per band of three wavelengths, and each band's tables are projected
// onto the renderer's three channels (680, 550, 440 nm) and summed.
//
// The parameters define a spectrum through their three samples: coefficients
// (Rayleigh, Mie, ozone) follow the power law through neighbouring samples
// (exact for Rayleigh's lambda^-4 and for a grey Mie), extended with the nearest
// segment's law; the solar irradiance and the ground albedo are piecewise linear,
// constant beyond the end samples (the reconstruction radiance_to_luminance()
// assumes).
//
// The projection keeps colour: the three channel values of an N-sample spectrum
// are those whose piecewise-linear reconstruction (the channel "hats") has the same
// CIE 1931 XYZ as the N-sample spectrum's. So luminance and chromaticity are
// exact for the reconstruction the renderer assumes, and N = 3 at the channel
// wavelengths is the identity.
#include "engine/atmosphere/atmosphere_parameters.hpp"

#include <cstdint>
#include <vector>

namespace skyglass::atmosphere {

/// The wavelengths the precomputation samples: the channels' own for n = 3,
/// otherwise n evenly spaced over [400, 700] nm (n a multiple of 3).
std::vector<double> sampled_wavelengths(uint32_t n, const Rgb& channels_nm = k_default_wavelengths_nm);

/// The parameters with each spectral field evaluated at three wavelengths (a band).
AtmosphereParameters parameters_at(const AtmosphereParameters& p, const Rgb& band_nm,
                                   const Rgb& channels_nm = k_default_wavelengths_nm);

/// For each sampled wavelength, its weight in each of the three channels (a 3 x N
/// matrix, one Rgb per sample): channel values = sum_i weights[i] * L(lambda_i).
std::vector<Rgb> channel_projection(const std::vector<double>& wavelengths_nm,
                                    const Rgb& channels_nm = k_default_wavelengths_nm);

/// CIE 1931 2-degree colour matching functions, the Wyman-Sloan-Shirley (2013)
/// multi-lobe fits; index 0 = x-bar, 1 = y-bar, 2 = z-bar.
double cie_1931(int index, double nm);

}  // namespace skyglass::atmosphere
