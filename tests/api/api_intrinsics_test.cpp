// Pinhole intrinsics and lens distortion end to end: unlit rectangles on black
// (plain lighting, no atmosphere) at known 3D points; the CPU projects each
// centre with OpenCV's model (skyglass::project_point: u = fx x' + cx with x'
// the distorted X/Z, pixel centres at integers) and the rendered marker's
// centroid must lie within 0.5 px of it. Distorted cameras are rendered as a
// wide pinhole view and resampled by the lens warp pass.
//
// Metric: radiance-weighted centroid of each marker's pixels (all lit pixels in
// a window of +-6 px around the prediction; the markers lie further apart). Each marker is sized to cover 6.5 pixels in
// u and v, so the centroid of the covered pixel centres is within 0.25 px of the
// true centre whatever the sub-pixel phase; the remaining budget is the
// projection's own error, which is what the test is for.
#include "skyglass/engine.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace skyglass {
// Readable test names in CTest instead of the parameter's bytes.
void PrintTo(const Distortion& d, std::ostream* os) {
  *os << (d.model == LensModel::Pinhole        ? "pinhole"
          : d.model == LensModel::BrownConrady ? "brown-conrady"
                                               : "kannala-brandt")
      << " k1 " << d.k1 << " k2 " << d.k2 << " k3 " << d.k3 << " k4 " << d.k4 << " p1 " << d.p1 << " p2 " << d.p2;
}
}  // namespace skyglass

namespace {

using namespace skyglass;

struct Marker {
  double x, y, z;  // world = camera space (identity pose), camera looks down -Z
};

constexpr uint32_t k_width = 160, k_height = 120;
constexpr Intrinsics k_k{150.0, 140.0, 77.3, 61.8};  // off-centre on purpose
constexpr double k_cover_px = 6.5;

// A unit quad in the xy plane facing +z; each marker scales it to its size.
std::filesystem::path write_markers(const std::filesystem::path& dir, const std::vector<Marker>& markers) {
  std::filesystem::create_directories(dir);
  const float pos[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
  const float nrm[] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  const uint16_t idx[] = {0, 1, 2, 0, 2, 3};
  std::ofstream bin(dir / "markers.bin", std::ios::binary);
  bin.write(reinterpret_cast<const char*>(pos), sizeof pos);
  bin.write(reinterpret_cast<const char*>(nrm), sizeof nrm);
  bin.write(reinterpret_cast<const char*>(idx), sizeof idx);
  bin.close();
  std::ostringstream nodes, list;
  for (size_t i = 0; i < markers.size(); ++i) {
    const Marker& m = markers[i];
    const double depth = -m.z;
    // Half extents that cover k_cover_px pixels at this depth.
    const double hx = 0.5 * k_cover_px * depth / k_k.fx, hy = 0.5 * k_cover_px * depth / k_k.fy;
    nodes << (i ? "," : "") << "{\"mesh\":0,\"translation\":[" << m.x << "," << m.y << "," << m.z << "],\"scale\":["
          << hx << "," << hy << ",1]}";
    list << (i ? "," : "") << i;
  }
  std::ofstream gltf(dir / "markers.gltf");
  gltf.precision(17);
  gltf << R"({"asset":{"version":"2.0"},"extensionsUsed":["KHR_materials_unlit"],
  "buffers":[{"uri":"markers.bin","byteLength":108}],
  "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":48},
                 {"buffer":0,"byteOffset":96,"byteLength":12}],
  "accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[-1,-1,0],"max":[1,1,0]},
               {"bufferView":1,"componentType":5126,"count":4,"type":"VEC3"},
               {"bufferView":2,"componentType":5123,"count":6,"type":"SCALAR"}],
  "materials":[{"pbrMetallicRoughness":{"baseColorFactor":[1,1,1,1]},"doubleSided":true,
                "extensions":{"KHR_materials_unlit":{}}}],
  "meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1},"indices":2,"material":0}]}],
  "nodes":[)"
       << nodes.str() << R"(],"scenes":[{"nodes":[)" << list.str() << R"(]}],"scene":0})";
  return dir / "markers.gltf";
}

class ApiIntrinsics : public ::testing::TestWithParam<Distortion> {};

TEST_P(ApiIntrinsics, MarkersLandAtTheProjectedPixels) {
  const Distortion lens = GetParam();
  const std::vector<Marker> markers = {
      {0.0, 0.0, -10.0}, {-4.0, 2.5, -12.0}, {3.5, -2.0, -9.0}, {-2.2, -2.6, -8.0},
      {6.0, 3.0, -15.0}, {-1.0, 3.0, -20.0}, {5.0, -3.5, -10.0}};  // near the corner: the lenses move it most
  const auto dir = std::filesystem::temp_directory_path() / ("skyglass-intrinsics-" + std::to_string(::getpid()));
  const std::filesystem::path path = write_markers(dir, markers);

  EngineOptions o = EngineOptions::from_environment();
  o.width = k_width;
  o.height = k_height;
  o.atmosphere.enabled = false;
  Engine engine(o);
  engine.load_scene(path);
  FrameRequest r;
  r.pose = CameraPose{{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0, 0.0}};
  r.intrinsics = k_k;
  r.distortion = lens;
  r.sun_direction = Vec3{0.0, 1.0, 0.0};
  const Frame f = engine.render(r);
  // Only a distorted camera adds the warp pass to the frame graph.
  bool warped = false;
  for (const PassTime& p : f.stats.passes) warped = warped || p.name == "lens_warp";
  EXPECT_EQ(warped, lens.model != LensModel::Pinhole);
  std::filesystem::remove_all(dir);

  // Every pixel is either black background or a white marker.
  size_t lit = 0;
  for (size_t p = 0; p < size_t(k_width) * k_height; ++p) lit += f.rgba32f[p * 4] > 0.5f ? 1 : 0;
  EXPECT_GT(lit, markers.size() * 20);

  double max_error = 0.0, max_shift = 0.0;
  for (const Marker& m : markers) {
    // OpenCV camera space: X right, Y down, Z forward.
    const double X = m.x, Y = -m.y, Z = -m.z;
    const std::array<double, 2> uv = *project_point(k_k, lens, {X, Y, Z});
    const double u = uv[0], v = uv[1];
    const std::array<double, 2> pinhole = *project_point(k_k, Distortion{}, {X, Y, Z});
    max_shift = std::max(max_shift, std::hypot(u - pinhole[0], v - pinhole[1]));
    double sum = 0.0, su = 0.0, sv = 0.0;
    for (int y = int(std::floor(v)) - 6; y <= int(std::ceil(v)) + 6; ++y)
      for (int x = int(std::floor(u)) - 6; x <= int(std::ceil(u)) + 6; ++x) {
        if (x < 0 || y < 0 || x >= int(k_width) || y >= int(k_height)) continue;
        const double w = f.rgba32f[(size_t(y) * k_width + x) * 4];
        sum += w;
        su += w * x;
        sv += w * y;
      }
    ASSERT_GT(sum, 15.0) << "no marker near (" << u << ", " << v << ")";
    EXPECT_NEAR(su / sum, u, 0.5) << "marker at " << m.x << ", " << m.y << ", " << m.z;
    EXPECT_NEAR(sv / sum, v, 0.5) << "marker at " << m.x << ", " << m.y << ", " << m.z;
    max_error = std::max({max_error, std::abs(su / sum - u), std::abs(sv / sum - v)});
  }
  // The lens really moved the markers (else this would only test the pinhole).
  if (lens.model != LensModel::Pinhole) {
    EXPECT_GT(max_shift, 2.0);
  }
  std::printf("largest centroid error %.3f px; the lens moves markers up to %.1f px\n", max_error, max_shift);
}

INSTANTIATE_TEST_SUITE_P(Lenses, ApiIntrinsics,
                         ::testing::Values(Distortion{},  // pinhole
                                                          // Barrel with tangential terms, as a wide automotive camera.
                                           Distortion{LensModel::BrownConrady, -0.25, 0.06, 0.0, 0.0, 0.002, -0.001},
                                           // Equidistant fisheye.
                                           Distortion{LensModel::KannalaBrandt, 0.03, -0.01, 0.002, 0.0}),
                         [](const ::testing::TestParamInfo<Distortion>& p) {
                           return p.param.model == LensModel::Pinhole        ? std::string("Pinhole")
                                  : p.param.model == LensModel::BrownConrady ? std::string("BrownConrady")
                                                                             : std::string("KannalaBrandt");
                         });

}  // namespace
