#include "skyglass/error.hpp"

namespace skyglass {

const char* error_code_name(ErrorCode code) noexcept {
  switch (code) {
    case ErrorCode::InvalidOptions:
      return "invalid-options";
    case ErrorCode::InvalidScene:
      return "invalid-scene";
    case ErrorCode::InvalidRequest:
      return "invalid-request";
    case ErrorCode::Device:
      return "device";
    case ErrorCode::OutOfMemory:
      return "out-of-memory";
    case ErrorCode::Validation:
      return "validation";
    case ErrorCode::Internal:
      return "internal";
  }
  return "unknown";
}

Error::Error(ErrorCode code, const std::string& message)
    : std::runtime_error(std::string(error_code_name(code)) + ": " + message), code_(code), message_(message) {}

}  // namespace skyglass
