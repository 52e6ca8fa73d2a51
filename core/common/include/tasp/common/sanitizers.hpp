#pragma once
// Whether this build runs under AddressSanitizer (GCC's __SANITIZE_ADDRESS__
// or clang's __has_feature). Memory bounds depend on it: ASan's shadow
// reserves terabytes of address space, so RLIMIT_AS cannot be used there.

namespace tasp {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif
#else
inline constexpr bool kAddressSanitizer = false;
#endif

}  // namespace tasp
