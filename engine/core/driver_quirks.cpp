#include "engine/core/driver_quirks.hpp"

namespace skyglass::core {

DriverQuirks driver_quirks(const DeviceInfo& device) {
  // Seen on Mesa 22.3.6 / LLVM 15 (Debian 12); other 22.x releases share the code.
  const bool llvmpipe_22 = device.driver_name.find("llvmpipe") != std::string::npos &&
                           device.driver_info.find("Mesa 22.") != std::string::npos;
  DriverQuirks q;
  q.zero_storage_loads_in_helper_lanes = llvmpipe_22;
  q.noisy_anisotropic_magnification = llvmpipe_22;
  return q;
}

}  // namespace skyglass::core
