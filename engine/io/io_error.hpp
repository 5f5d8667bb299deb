// The one exception type of skyglass_io.
#pragma once

#include <stdexcept>

namespace skyglass::io {

/// A file could not be written or read. what() names the file and the cause
/// (permission denied, disk full, not an EXR...).
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace skyglass::io
