#include "tools/cli/sky_command.hpp"

#include "engine/core/context.hpp"
#include "engine/io/atomic_write.hpp"
#include "engine/io/io_error.hpp"
#include "passes/atmosphere/atmosphere_luts.hpp"
#include "passes/atmosphere/lut_readback.hpp"
#include "passes/atmosphere/sky_query_node.hpp"
#include "rendergraph/executor/executor.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace skyglass::cli {

std::vector<glm::vec4> read_sky_queries(const std::filesystem::path& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read " + path.string());
  std::vector<glm::vec4> queries;
  std::string line;
  for (int number = 1; std::getline(f, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    if (number == 1 && line.find_first_of("abcdefghijklmnopqrstuvwxyz") != std::string::npos) continue;  // header
    std::stringstream ss(line);
    float v[4];
    char comma = 0;
    bool ok = bool(ss >> v[0]);
    for (int i = 1; ok && i < 4; ++i) ok = (ss >> comma) && comma == ',' && (ss >> v[i]);
    std::string rest;
    ss >> rest;
    if (!ok || !rest.empty() || !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]) ||
        !std::isfinite(v[3]) || v[0] < 0.0f)
      throw std::runtime_error(path.string() + ":" + std::to_string(number) +
                               ": expected altitude_m (>= 0),view_zenith_deg,sun_zenith_deg,view_sun_azimuth_deg");
    queries.emplace_back(v[0], v[1], v[2], v[3]);
  }
  if (queries.empty()) throw std::runtime_error(path.string() + " has no query rows");
  if (queries.size() > (1u << 22)) throw std::runtime_error(path.string() + ": more than 4194304 queries");
  return queries;
}

std::string format_sky_results(const std::vector<glm::vec4>& queries, const std::vector<glm::vec4>& results) {
  std::string out =
      "altitude_m,view_zenith_deg,sun_zenith_deg,view_sun_azimuth_deg,radiance_r,radiance_g,radiance_b,"
      "luminance_cd_m2,transmittance_r,transmittance_g,transmittance_b,sun_irradiance_r,sun_irradiance_g,"
      "sun_irradiance_b,sky_irradiance_r,sky_irradiance_g,sky_irradiance_b\n";
  char row[512];
  for (size_t i = 0; i < queries.size(); ++i) {
    const glm::vec4& q = queries[i];
    const glm::vec4* r = &results[passes::atmosphere::SkyQueryNode::k_vec4_per_result * i];
    std::snprintf(row, sizeof row, "%g,%g,%g,%g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g\n",
                  q.x, q.y, q.z, q.w, r[0].x, r[0].y, r[0].z, r[0].w, r[1].x, r[1].y, r[1].z, r[2].x, r[2].y, r[2].z,
                  r[3].x, r[3].y, r[3].z);
    out += row;
  }
  return out;
}

int run_sky_command(const std::filesystem::path& in, const std::filesystem::path& out,
                    const atmosphere::AtmosphereParameters& params, const atmosphere::LutSettings& settings,
                    const passes::atmosphere::LutCacheOptions& cache_options) {
  const std::vector<glm::vec4> queries = read_sky_queries(in);
  core::Context ctx(core::ContextOptions::from_environment());
  passes::atmosphere::AtmosphereLuts luts(ctx);
  luts.configure(params, settings);
  passes::atmosphere::SkyQueryNode query_node(ctx);
  rg::Executor executor(ctx);
  std::unique_ptr<passes::atmosphere::LutCache> cache;
  if (!cache_options.directory.empty()) cache = std::make_unique<passes::atmosphere::LutCache>(ctx, cache_options);
  passes::atmosphere::RunRequest request;
  request.cache = cache.get();
  request.queries = queries;
  request.mode = passes::atmosphere::QueryMode::SkyView;
  const passes::atmosphere::PrecomputeRun run = passes::atmosphere::run_frame(ctx, executor, luts, &query_node, request);
  const std::string text = format_sky_results(queries, run.results);
  io::write_file_atomic(out, [&](const std::filesystem::path& tmp) {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    if (!f) throw io::IoError("cannot write " + tmp.string());
  });
  std::cerr << "skyglass: " << queries.size() << " sky queries (" << run.orders << " orders) -> " << out.string()
            << "\n";
  return 0;
}

}  // namespace skyglass::cli
