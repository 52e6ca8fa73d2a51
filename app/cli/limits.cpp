#include "limits.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <cmath>

#include "tasp/common/sanitizers.hpp"

namespace tasp::cli {

std::string applyMemoryLimit(std::optional<double> mb) {
  rlim_t bytes = 0;
  if (mb) {
    if (*mb <= 0) return "";
    if (!std::isfinite(*mb) || *mb > 1e12) return "";  // no such machine: no limit
    bytes = static_cast<rlim_t>(*mb * 1024.0 * 1024.0);
  } else {
    if (kAddressSanitizer) return "";
    const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
    if (pages <= 0 || page <= 0) return "";
    bytes = static_cast<rlim_t>(pages) / 4 * 3 * static_cast<rlim_t>(page);
  }
  rlimit lim{};
  if (::getrlimit(RLIMIT_AS, &lim) != 0) return "could not read the memory limit";
  if (lim.rlim_max != RLIM_INFINITY && bytes > lim.rlim_max) bytes = lim.rlim_max;
  // An explicit limit is hard; the default only soft (a caller may raise it).
  if (lim.rlim_cur != RLIM_INFINITY && lim.rlim_cur < bytes && !mb) return "";
  lim.rlim_cur = bytes;
  if (mb) lim.rlim_max = bytes;
  if (::setrlimit(RLIMIT_AS, &lim) != 0) return "could not set the memory limit";
  return "";
}

}  // namespace tasp::cli
