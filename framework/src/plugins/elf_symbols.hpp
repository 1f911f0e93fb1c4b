// Whether a shared library exports a symbol, read from its ELF dynamic symbol table without
// loading it: loading runs the library's constructors, which a file that is no plugin must
// never get to do.
#pragma once

#include <filesystem>
#include <string_view>

namespace millsim {

// True when `file` is a 64-bit ELF shared object whose dynamic symbol table defines `name`;
// false for anything else (not ELF, 32-bit, truncated, no such symbol).
bool elf_exports(const std::filesystem::path& file, std::string_view name);

} // namespace millsim
