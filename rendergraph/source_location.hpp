#pragma once
// Where a graph declaration was made, for error messages: std::source_location
// where the standard library provides it. clang 14 with libstdc++ 12 has no
// __builtin_source_location, so <source_location> declares nothing there; the
// same interface is then built from __builtin_FILE, __builtin_FUNCTION,
// __builtin_LINE and __builtin_COLUMN, which GCC and clang both have.
#include <version>

#if defined(__cpp_lib_source_location)
#include <source_location>

namespace skyglass::rg {
using SourceLocation = std::source_location;
}  // namespace skyglass::rg

#else
#include <cstdint>

namespace skyglass::rg {

class SourceLocation {
 public:
  static constexpr SourceLocation current(const char* file = __builtin_FILE(),
                                          const char* function = __builtin_FUNCTION(),
                                          std::uint_least32_t line = __builtin_LINE(),
                                          std::uint_least32_t column = __builtin_COLUMN()) noexcept {
    SourceLocation l;
    l.file_ = file;
    l.function_ = function;
    l.line_ = line;
    l.column_ = column;
    return l;
  }
  constexpr SourceLocation() noexcept = default;
  constexpr const char* file_name() const noexcept { return file_; }
  constexpr const char* function_name() const noexcept { return function_; }
  constexpr std::uint_least32_t line() const noexcept { return line_; }
  constexpr std::uint_least32_t column() const noexcept { return column_; }

 private:
  const char* file_ = "";
  const char* function_ = "";
  std::uint_least32_t line_ = 0;
  std::uint_least32_t column_ = 0;
};

}  // namespace skyglass::rg
#endif
