#pragma once
// EngineOptions and FrameRequest -> what the renderer takes: the camera's
// ViewSetup, the RenderConfig of the options and the FrameInputs of the
// request, with every value checked (Error InvalidOptions / InvalidRequest
// otherwise) and the scene file's sun, visibility and exposure filling what the
// request leaves unset. Pure CPU code, unit-tested without a device.
#include "engine/renderer/renderer.hpp"
#include "engine/scene/scene_file.hpp"
#include "engine/scene/view.hpp"
#include "skyglass/types.hpp"

namespace skyglass::api {

/// The view of `request` for an image of width x height.
scene::ViewSetup view_of(const FrameRequest& request, uint32_t width, uint32_t height);

/// Pinhole projection to Vulkan clip space from OpenCV intrinsics (pixel centres
/// at integers, v down); depth as scene::vulkan_perspective.
glm::mat4 intrinsics_projection(const Intrinsics& k, uint32_t width, uint32_t height, float znear, float zfar);

/// The atmosphere tables' settings: the preset `fast` picks, refined by `knobs`.
/// Throws Error InvalidOptions naming every bad knob.
atmosphere::LutSettings lut_settings_of(bool fast, const LutOptions& knobs);

/// Every field of `settings` as knobs: lut_settings_of(false, lut_options_of(s))
/// gives `s` back (benchmarks that sweep table settings use it).
LutOptions lut_options_of(const atmosphere::LutSettings& settings);

/// The engine configuration of `options`, every value checked (Error
/// InvalidOptions naming the field otherwise).
renderer::RenderConfig config_of(const EngineOptions& options);

/// This frame's inputs. The one place the precedence of the sun, visibility
/// and exposure is decided: the request's value, else the scene file's
/// (`scene_file` may be null), else the options' default.
renderer::FrameInputs inputs_of(const FrameRequest& request, const EngineOptions& options,
                                const scene::SceneFile* scene_file);

/// config_of(options) and inputs_of(...) together: what Renderer::render() takes.
renderer::FrameSettings settings_of(const FrameRequest& request, const EngineOptions& options,
                                    const scene::SceneFile* scene_file);

/// The pose of a glTF camera-to-world matrix (scale removed).
CameraPose pose_of(const glm::mat4& camera_to_world);

}  // namespace skyglass::api
