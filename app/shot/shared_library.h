// Loading a shared library at run time (dlopen), so that rt-shot starts on a system without it
// and can say what is missing.
#pragma once

#include <exception>
#include <string>

namespace rt {

// Opens `soname` for the rest of the process, or returns null and sets `error` (dlerror's text).
// Never closed: Mesa keeps threads and exit handlers inside, and LeakSanitizer can name a leak's
// library (tests/lsan.supp) only while it is loaded.
void* open_shared_library(const char* soname, std::string& error);

// The address of `symbol` in `library`; throws std::runtime_error naming both when it is missing.
void* shared_library_symbol(void* library, const char* soname, const char* symbol);

// Sets the function pointer `function` to `symbol` of `library`, or throws as above.
template <class F>
void bind_symbol(F& function, void* library, const char* soname, const char* symbol) {
    function = reinterpret_cast<F>(shared_library_symbol(library, soname, symbol));
}

// Opens `soname` and fills `functions` (a struct of function pointers) with `fill(f, symbol)`,
// which sets each member of f with symbol(member, "name"); `functions` changes only when all
// were found. False, with the reason in `error`, when the library or a symbol is missing.
template <class Functions, class Fill>
bool load_shared_library(const char* soname, Functions& functions, std::string& error, Fill fill) {
    void* library = open_shared_library(soname, error);
    if (!library) return false;
    try {
        Functions f;
        fill(f, [&](auto& function, const char* symbol) { bind_symbol(function, library, soname, symbol); });
        functions = f;
    } catch (const std::exception& e) {
        error = e.what();
        return false;
    }
    return true;
}

}  // namespace rt
