#include "elf_needed.hpp"

#include <elf.h>

#include <cstring>
#include <fstream>
#include <iterator>

namespace gazelight::test {
namespace {

/// ELF32 or ELF64 types, so that one reader walks both classes.
template <typename Ehdr, typename Shdr, typename Dyn>
Result<std::vector<std::string>> needed_of(const std::string& bytes, const std::string& name) {
  if (bytes.size() < sizeof(Ehdr)) return Error{name + ": too short for an ELF header"};
  Ehdr header;
  std::memcpy(&header, bytes.data(), sizeof header);
  const auto section = [&](size_t index) -> Result<Shdr> {
    const size_t at = static_cast<size_t>(header.e_shoff) + index * sizeof(Shdr);
    if (index >= header.e_shnum || at + sizeof(Shdr) > bytes.size())
      return Error{name + ": bad section header"};
    Shdr s;
    std::memcpy(&s, bytes.data() + at, sizeof s);
    return s;
  };
  for (size_t i = 0; i < header.e_shnum; ++i) {
    Result<Shdr> dynamic = section(i);
    if (!dynamic.ok()) return dynamic.error();
    if (dynamic->sh_type != SHT_DYNAMIC) continue;
    Result<Shdr> strings = section(dynamic->sh_link);
    if (!strings.ok()) return strings.error();
    if (dynamic->sh_offset + dynamic->sh_size > bytes.size() ||
        strings->sh_offset + strings->sh_size > bytes.size())
      return Error{name + ": dynamic section outside the file"};
    std::vector<std::string> needed;
    for (size_t at = 0; at + sizeof(Dyn) <= dynamic->sh_size; at += sizeof(Dyn)) {
      Dyn entry;
      std::memcpy(&entry, bytes.data() + dynamic->sh_offset + at, sizeof entry);
      if (entry.d_tag == DT_NULL) break;
      if (entry.d_tag != DT_NEEDED) continue;
      if (entry.d_un.d_val >= strings->sh_size) return Error{name + ": DT_NEEDED outside the string table"};
      const char* text = bytes.data() + strings->sh_offset + entry.d_un.d_val;
      needed.emplace_back(text, strnlen(text, strings->sh_size - entry.d_un.d_val));
    }
    return needed;
  }
  return Error{name + ": no dynamic section (a static program?)"};
}

}  // namespace

Result<std::vector<std::string>> elf_needed_libraries(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path.string() + ": cannot open"};
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (bytes.size() < EI_NIDENT || std::memcmp(bytes.data(), ELFMAG, SELFMAG) != 0)
    return Error{path.string() + ": not an ELF file"};
  if (bytes[EI_DATA] != ELFDATA2LSB) return Error{path.string() + ": not a little-endian ELF file"};
  if (bytes[EI_CLASS] == ELFCLASS64)
    return needed_of<Elf64_Ehdr, Elf64_Shdr, Elf64_Dyn>(bytes, path.string());
  if (bytes[EI_CLASS] == ELFCLASS32)
    return needed_of<Elf32_Ehdr, Elf32_Shdr, Elf32_Dyn>(bytes, path.string());
  return Error{path.string() + ": unknown ELF class"};
}

}  // namespace gazelight::test
