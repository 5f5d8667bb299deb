#pragma once
// skyglass::Error: the one exception type the public API throws. Every public
// call either succeeds or throws Error with a message that names what was wrong
// and what to do; nothing in the API aborts the host process.
#include "skyglass/export.hpp"

#include <stdexcept>
#include <string>

namespace skyglass {

/// What kind of problem an Error reports, for hosts that react per kind.
enum class ErrorCode {
  InvalidOptions,  ///< EngineOptions out of range (the Engine was not created)
  InvalidScene,    ///< the scene file could not be read or is malformed; the previous scene stays loaded
  InvalidRequest,  ///< a FrameRequest out of range, or render() before any scene was loaded
  Device,          ///< no matching Vulkan device, device loss, a driver error
  OutOfMemory,     ///< a frame needs more device memory than the device or EngineOptions::memory_budget_bytes
                   ///< allows; the message names the resource and the size. The Engine stays usable
                   ///< (render smaller, or raise the budget).
  Validation,      ///< EngineOptions::validation_fatal and the validation layer reported a message
  Internal,        ///< a bug in Skyglass: please report the message
};

/// "invalid-options", "invalid-scene", ...
SKYGLASS_API const char* error_code_name(ErrorCode code) noexcept;

/// Thrown by every public call that fails. what() is "<code>: <message>".
class SKYGLASS_API Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message);
  ErrorCode code() const noexcept { return code_; }
  /// The message without the code prefix.
  const std::string& message() const noexcept { return message_; }

 private:
  ErrorCode code_;
  std::string message_;
};

}  // namespace skyglass
