#pragma once
// File helpers shared by the `tasp` commands.
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace tasp::cli {

// Writes through a temporary file and a rename, so a crash or a kill while
// writing never leaves a truncated file behind.
inline bool writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return false;
    out << text;
    out.flush();
    if (!out) return false;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  return !ec;
}

}  // namespace tasp::cli
