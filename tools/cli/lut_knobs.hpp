#pragma once
// The atmosphere LUT knobs of the command line (--orders, --adaptive, --lut-fp32,
// table sizes, density directions) applied onto LutSettings, shared by render,
// sky and luts so that every command reads the same flags the same way.
#include "engine/atmosphere/lut_settings.hpp"
#include "tools/cli/cli_options.hpp"

namespace skyglass::cli {

/// `base` with the knobs the command line gave applied on top.
atmosphere::LutSettings apply_lut_knobs(const Options& o, atmosphere::LutSettings base);

}  // namespace skyglass::cli
