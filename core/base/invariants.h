// Checks of invariants that cost a pass over a structure, made in debug builds and in builds with
// RT_CHECK_INVARIANTS (the sanitizer presets turn it on), compiled out elsewhere: a failed check
// names what broke and where, then aborts, so a test run stops at the first broken structure
// rather than at a wrong pixel later.
#pragma once

namespace rt {

#if !defined(NDEBUG) || defined(RT_CHECK_INVARIANTS)
inline constexpr bool kCheckInvariants = true;
#else
inline constexpr bool kCheckInvariants = false;
#endif

[[noreturn]] void invariant_failed(const char* what, const char* detail, const char* file, int line);

}  // namespace rt

// `fault` is an expression giving "" when the invariant holds, else what is wrong (a std::string);
// it is evaluated only when checks are on.
#define RT_CHECK_INVARIANT(what, fault)                                                                  \
    do {                                                                                                 \
        if constexpr (::rt::kCheckInvariants) {                                                          \
            const auto rt_fault_ = (fault);                                                              \
            if (!rt_fault_.empty()) ::rt::invariant_failed(what, rt_fault_.c_str(), __FILE__, __LINE__); \
        }                                                                                                \
    } while (0)
