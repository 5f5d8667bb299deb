#pragma once
// `skyglass luts --out DIR [LUT knobs]`: runs the atmosphere precompute once, with
// each step submitted on its own so that its wall-clock time can be printed, and
// writes every table the renderer reads as a 32-bit float EXR (layout in
// docs/atmosphere-luts.md; each file's header repeats it).
#include "engine/atmosphere/atmosphere_parameters.hpp"
#include "engine/atmosphere/lut_settings.hpp"

#include "passes/atmosphere/lut_cache.hpp"

#include <filesystem>

namespace skyglass::cli {

/// Writes DIR/{transmittance,scattering,single_mie,irradiance}.exr atomically
/// (DIR is created if missing; an empty `out_dir` writes none) and prints the
/// per-step table on stdout; returns 0. With a cache directory, tables found
/// there are uploaded instead of computed (the steps they replace are not
/// listed) and computed ones are written there (`luts --into-cache`).
int run_luts_command(const std::filesystem::path& out_dir, const atmosphere::AtmosphereParameters& params,
                     const atmosphere::LutSettings& settings,
                     const passes::atmosphere::LutCacheOptions& cache);

}  // namespace skyglass::cli
