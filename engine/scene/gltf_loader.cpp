// load_gltf(): file checks, tinygltf parsing, then the conversion steps in
// gltf_*.cpp. tinygltf parses JSON and decodes images; everything it hands
// back is treated as untrusted and validated before use.
#include "engine/scene/gltf_context.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <cctype>
#include <iterator>
#include <string_view>
#include <limits>
#include <system_error>

namespace skyglass::scene {
namespace gltf {

void Context::fail(const std::string& what) const { throw SceneError(file + ": " + what); }

void Context::warn(const std::string& what) const { warnings.push_back(file + ": " + what); }

void Context::check_index(int index, std::size_t size, const char* kind, const std::string& user) const {
  if (index < 0 || static_cast<std::size_t>(index) >= size)
    fail(user + " refers to " + kind + " " + std::to_string(index) + ", but the file has " +
         std::to_string(size) + ": the file is corrupt; re-export it");
}

}  // namespace gltf

namespace {

// A GLB starts with magic, version, total length (all little-endian uint32).
constexpr std::size_t k_glb_header = 12;

uint32_t le32(std::string_view bytes, std::size_t at) {
  return static_cast<uint32_t>(static_cast<unsigned char>(bytes[at])) |
         static_cast<uint32_t>(static_cast<unsigned char>(bytes[at + 1])) << 8 |
         static_cast<uint32_t>(static_cast<unsigned char>(bytes[at + 2])) << 16 |
         static_cast<uint32_t>(static_cast<unsigned char>(bytes[at + 3])) << 24;
}

std::string read_file(const std::filesystem::path& path, const std::string& name) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw SceneError("cannot access scene file " + name + ": " + ec.message());
  if (!std::filesystem::exists(status))
    throw SceneError("scene file not found: " + name + " (check the path and the working directory)");
  if (!std::filesystem::is_regular_file(status)) throw SceneError(name + " is not a regular file; pass a .gltf or .glb file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError("cannot open scene file " + name + ": " + std::strerror(errno));
  std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw SceneError("cannot read scene file " + name + ": " + std::strerror(errno));
  return bytes;
}

// Checked here rather than left to tinygltf so a cut-off download gets a
// message that says so.
void check_glb_header(std::string_view bytes, const std::string& name) {
  if (bytes.size() < 20)
    throw SceneError(name + " is truncated: a GLB needs at least 20 bytes, the file has " +
                     std::to_string(bytes.size()) + "; re-download or re-export it");
  const uint32_t version = le32(bytes, 4), length = le32(bytes, 8);
  if (version != 2)
    throw SceneError(name + " is a GLB of version " + std::to_string(version) + "; only glTF 2.0 is supported");
  if (length > bytes.size())
    throw SceneError(name + " is truncated: its GLB header declares " + std::to_string(length) +
                     " bytes but the file has " + std::to_string(bytes.size()) + "; re-download or re-export it");
  if (length < k_glb_header)
    throw SceneError(name + " is corrupt: its GLB header declares a length of " + std::to_string(length) + " bytes");
}

std::string extension_of(const std::string& name) {
  std::string ext = std::filesystem::path(name).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

tinygltf::Model parse(std::string_view bytes, const std::string& name, const std::filesystem::path& base,
                      std::vector<std::string>& warnings) {
  const bool glb = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
  if (!glb && extension_of(name) == ".glb")
    throw SceneError(name + " is not a glTF/GLB file: it does not start with the GLB magic 'glTF'");
  if (glb) check_glb_header(bytes, name);
  if (bytes.size() > std::numeric_limits<unsigned int>::max())
    throw SceneError(name + " is larger than 4 GiB, which tinygltf cannot load");

  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&gltf::load_image_checked, const_cast<std::string*>(&name));
  tinygltf::Model model;
  std::string err, warn;
  const std::string base_dir = base.string();
  bool ok = false;
  try {
    ok = glb ? loader.LoadBinaryFromMemory(&model, &err, &warn,
                                           reinterpret_cast<const unsigned char*>(bytes.data()),
                                           static_cast<unsigned int>(bytes.size()), base_dir)
             : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(),
                                          static_cast<unsigned int>(bytes.size()), base_dir);
  } catch (const SceneError&) {  // from load_image_checked: already says what is wrong
    throw;
  } catch (const std::exception& e) {  // e.g. a JSON type error deep in tinygltf
    ok = false;
    err = e.what();
  }
  if (!ok) {
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    throw SceneError(name + " is not a glTF/GLB file: " + (err.empty() ? "tinygltf could not parse it" : err));
  }
  // tinygltf's own warnings (e.g. unknown properties) go with ours.
  for (std::size_t start = 0; start < warn.size();) {
    const std::size_t end = std::min(warn.find('\n', start), warn.size());
    if (end > start) warnings.push_back(name + ": " + warn.substr(start, end - start));
    start = end + 1;
  }
  return model;
}

void check_extensions(const gltf::Context& ctx) {
  const auto& supported = supported_required_extensions();
  auto is_supported = [&](const std::string& e) {
    return std::find(supported.begin(), supported.end(), e) != supported.end();
  };
  std::string missing;
  for (const std::string& e : ctx.model.extensionsRequired)
    if (!is_supported(e)) missing += (missing.empty() ? "" : ", ") + e;
  if (!missing.empty()) {
    std::string have;
    for (const std::string& e : supported) have += (have.empty() ? "" : ", ") + e;
    ctx.fail("requires the glTF extension(s) " + missing + ", which Skyglass does not support (supported: " +
             (have.empty() ? "none" : have) + "); use a model that does not require them");
  }
  const auto& handled = handled_extensions();
  for (const std::string& e : ctx.model.extensionsUsed)
    if (std::find(handled.begin(), handled.end(), e) == handled.end())
      ctx.warn("uses the glTF extension " + e + ", which Skyglass ignores; the result may differ from the author's intent");
}

}  // namespace

const std::vector<std::string>& supported_required_extensions() {
  static const std::vector<std::string> list = {"EXT_mesh_gpu_instancing", "KHR_materials_emissive_strength",
                                                "KHR_materials_unlit", "KHR_texture_transform"};
  return list;
}

const std::vector<std::string>& handled_extensions() {
  static const std::vector<std::string> list = [] {
    std::vector<std::string> l = supported_required_extensions();
    l.push_back("KHR_materials_transmission");  // approximated, see Material::transmission
    return l;
  }();
  return list;
}

Scene load_gltf(const std::filesystem::path& path) {
  const std::string name = path.string();
  return load_gltf_from_memory(read_file(path, name), name, path.parent_path());
}

Scene load_gltf_from_memory(std::string_view bytes, const std::string& name, const std::filesystem::path& base_dir) {
  Scene scene;
  scene.source = name;
  const tinygltf::Model model = parse(bytes, name, base_dir, scene.warnings);

  const gltf::Context ctx{model, name, scene.warnings};
  check_extensions(ctx);

  gltf::convert_images(ctx, scene);
  gltf::convert_samplers(ctx, scene);
  gltf::convert_materials(ctx, scene);
  bool needs_default = false;
  const auto default_material = static_cast<uint32_t>(scene.materials.size());
  gltf::convert_meshes(ctx, default_material, needs_default, scene);
  if (needs_default || scene.materials.empty()) {
    Material fallback;
    fallback.name = "default";
    scene.materials.push_back(fallback);
  }
  gltf::convert_nodes(ctx, scene);

  if (scene.draws.empty()) {
    std::string why = "has nothing to draw: no node of the scene has a mesh with a TRIANGLES primitive";
    if (!scene.warnings.empty()) why += " (" + scene.warnings.front() + ")";
    ctx.fail(why + "; check the file in a glTF viewer");
  }
  return scene;
}

}  // namespace skyglass::scene
