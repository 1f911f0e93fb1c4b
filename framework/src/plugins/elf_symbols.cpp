#include "plugins/elf_symbols.hpp"

#include <elf.h>

#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace millsim {

namespace {

// Reads `n` bytes at `offset` into `out`; false when the file is shorter.
bool read_at(std::ifstream& in, uint64_t offset, void* out, size_t n) {
  in.seekg(static_cast<std::streamoff>(offset));
  return static_cast<bool>(in.read(static_cast<char*>(out), static_cast<std::streamsize>(n)));
}

} // namespace

bool elf_exports(const std::filesystem::path& file, std::string_view name) {
  std::ifstream in(file, std::ios::binary);
  Elf64_Ehdr header{};
  if (!in || !read_at(in, 0, &header, sizeof header)) return false;
  if (std::memcmp(header.e_ident, ELFMAG, SELFMAG) != 0 || header.e_ident[EI_CLASS] != ELFCLASS64 ||
      header.e_type != ET_DYN || header.e_shentsize != sizeof(Elf64_Shdr) || header.e_shnum > 4096)
    return false;
  std::vector<Elf64_Shdr> sections(header.e_shnum);
  if (!read_at(in, header.e_shoff, sections.data(), sections.size() * sizeof(Elf64_Shdr)))
    return false;
  for (const Elf64_Shdr& s : sections) {
    if (s.sh_type != SHT_DYNSYM || s.sh_entsize != sizeof(Elf64_Sym) ||
        s.sh_link >= sections.size())
      continue;
    const Elf64_Shdr& strings = sections[s.sh_link];
    constexpr uint64_t max_table = 64u << 20; // a plugin's tables are kilobytes
    if (s.sh_size > max_table || strings.sh_size > max_table) return false;
    std::vector<Elf64_Sym> symbols(s.sh_size / sizeof(Elf64_Sym));
    std::string names(strings.sh_size, '\0');
    if (!read_at(in, s.sh_offset, symbols.data(), symbols.size() * sizeof(Elf64_Sym)) ||
        !read_at(in, strings.sh_offset, names.data(), names.size()))
      return false;
    for (const Elf64_Sym& sym : symbols) {
      if (sym.st_shndx == SHN_UNDEF || sym.st_name >= names.size()) continue;
      if (std::string_view(names.c_str() + sym.st_name) == name) return true;
    }
  }
  return false;
}

} // namespace millsim
