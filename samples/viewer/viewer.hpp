#pragma once
// The transparency samples' viewer: one renderer with a fixed transparency
// technique, shown in a window (camera, sun and view keys, a frame and
// per-pass time readout) or run headless for a fixed number of frames that it
// writes to disk with their timings.
#include "samples/viewer/viewer_options.hpp"

namespace skyglass::viewer {

/// Runs the sample; returns the exit code (0, or 3 when validation reported
/// messages). Throws on errors (main prints them).
int run_viewer(const ViewerOptions& options);

}  // namespace skyglass::viewer
