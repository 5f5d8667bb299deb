#pragma once
// The command line as the public API sees it: the EngineOptions and the
// FrameRequest that `skyglass` options ask for. The CLI decides nothing the
// Engine decides (sun, exposure and visibility precedence, LUT presets): it
// only fills what was given on the command line and leaves the rest unset.
#include "skyglass/engine.hpp"
#include "tools/cli/cli_options.hpp"

#include <vector>

namespace skyglass::cli {

/// EngineOptions::from_environment() with everything the command line sets.
EngineOptions engine_options(const Options& o);

/// The camera `o` asks for among the loaded scene's `views` (Engine::views()):
/// --eye/--look-at, --view NAME, --camera N (the Nth glTF camera), else the
/// first view. Throws std::runtime_error naming the views there are.
SceneView pick_view(const std::vector<SceneView>& views, const Options& o);

/// The frame request of `view` with the command line's sun, exposure,
/// visibility and outputs.
FrameRequest frame_request(const Options& o, const SceneView& view);

}  // namespace skyglass::cli
