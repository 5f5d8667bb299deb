#pragma once
// `skyglass sky --in QUERIES.csv --out RESULT.csv`: evaluates, on the GPU with
// the renderer's own shader functions, the sky seen by a viewer for each row
// `altitude_m,view_zenith_deg,sun_zenith_deg,view_sun_azimuth_deg` (azimuth 0 =
// looking toward the sun). See sky_command.cpp for the output columns.
#include "engine/atmosphere/atmosphere_parameters.hpp"
#include "engine/atmosphere/lut_settings.hpp"

#include <glm/glm.hpp>

#include "passes/atmosphere/lut_cache.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace skyglass::cli {

/// Parses the query CSV (an optional header line, '#' comments); throws
/// std::runtime_error naming the file and line of a bad row.
std::vector<glm::vec4> read_sky_queries(const std::filesystem::path& path);

/// The result CSV text for queries and their 5-vec4 results.
std::string format_sky_results(const std::vector<glm::vec4>& queries, const std::vector<glm::vec4>& results);

/// Runs the precompute and the queries; writes `out` atomically; returns 0.
int run_sky_command(const std::filesystem::path& in, const std::filesystem::path& out,
                    const atmosphere::AtmosphereParameters& params, const atmosphere::LutSettings& settings,
                     const passes::atmosphere::LutCacheOptions& cache);

}  // namespace skyglass::cli
