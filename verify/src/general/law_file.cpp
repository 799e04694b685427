#include "law_file.hpp"

#include <elf.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <string_view>

#include "check_text.hpp"
#include "mintime/error.hpp"

namespace mintime {
namespace {

// A law library larger than this is refused before it is read.
constexpr std::size_t largest_law_file = std::size_t{256} << 20;

// The file's bytes, or InvalidInput for what is not a regular file of a sane size.
std::string read_law_file(const std::string& path, const std::string& field) {
  struct stat s {};
  if (::stat(path.c_str(), &s) != 0)
    throw InvalidInput(field, path, std::string("cannot be read: ") + std::strerror(errno));
  if (!S_ISREG(s.st_mode)) throw InvalidInput(field, path, "is not a regular file (a shared library is one)");
  if (static_cast<std::size_t>(s.st_size) > largest_law_file)
    throw InvalidInput(field, path, "is larger than 256 MiB: no law library is");
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.eof() && in.fail()) throw InvalidInput(field, path, "cannot be read");
  return bytes;
}

// This process's own ELF header: the class and machine a library must have to load here.
Elf64_Ehdr own_header() {
  Elf64_Ehdr h{};
  std::ifstream self("/proc/self/exe", std::ios::binary);
  self.read(reinterpret_cast<char*>(&h), sizeof h);
  return h;
}

std::string machine_name(unsigned machine) {
  static const std::map<unsigned, const char*> names = {{EM_386, "i386"},         {EM_ARM, "ARM"},
                                                        {EM_X86_64, "x86-64"},    {EM_AARCH64, "AArch64"},
                                                        {EM_RISCV, "RISC-V"},     {EM_PPC64, "PowerPC64"},
                                                        {EM_S390, "S/390"},       {EM_MIPS, "MIPS"}};
  const auto it = names.find(machine);
  return it != names.end() ? std::string(it->second) : "machine " + std::to_string(machine);
}

// The header checked: ELF, a shared object, of this process's class, byte order and machine.
Elf64_Ehdr checked_header(const std::string& bytes, const std::string& path, const std::string& field) {
  if (bytes.size() < SELFMAG || std::memcmp(bytes.data(), ELFMAG, SELFMAG) != 0)
    throw InvalidInput(field, path, "is not an ELF shared library: it begins " + detail::quoted_bytes(bytes, 16));
  const Elf64_Ehdr own = own_header();
  if (bytes.size() < EI_NIDENT || bytes[EI_CLASS] != own.e_ident[EI_CLASS])
    throw InvalidInput(field, path, bytes.size() > EI_CLASS && bytes[EI_CLASS] == ELFCLASS32
                                        ? "is a 32-bit ELF file: this mintime loads 64-bit libraries"
                                        : "is an ELF file of another class than this mintime's");
  if (bytes.size() < sizeof(Elf64_Ehdr)) throw InvalidInput(field, path, "is truncated: it ends inside its ELF header");
  Elf64_Ehdr h{};
  std::memcpy(&h, bytes.data(), sizeof h);
  if (h.e_ident[EI_DATA] != own.e_ident[EI_DATA])
    throw InvalidInput(field, path, "is an ELF file of the other byte order");
  if (h.e_machine != own.e_machine)
    throw InvalidInput(field, path, "is an ELF file for " + machine_name(h.e_machine) + ", not for this machine (" +
                                        machine_name(own.e_machine) + ")");
  if (h.e_type != ET_DYN)
    throw InvalidInput(field, path,
                       h.e_type == ET_EXEC  ? "is an executable, not a shared library (link it with -shared)"
                       : h.e_type == ET_REL ? "is an object file, not a shared library (link it with -shared)"
                                            : "is not an ELF shared library");
  return h;
}

// Whether [offset, offset + size) lies inside a file of `file` bytes.
bool inside(std::uint64_t offset, std::uint64_t size, std::size_t file) {
  return offset <= file && size <= file - offset;
}

// Every loadable segment and the section table inside the file: a truncated library is refused
// here rather than faulting (SIGBUS) when it is mapped.
void require_whole(const std::string& bytes, const Elf64_Ehdr& h, const std::string& path, const std::string& field) {
  const std::string truncated = "is truncated: it is " + std::to_string(bytes.size()) + " bytes, ";
  const std::uint64_t program_headers = std::uint64_t{h.e_phnum} * sizeof(Elf64_Phdr);
  if (h.e_phentsize != sizeof(Elf64_Phdr) || !inside(h.e_phoff, program_headers, bytes.size()))
    throw InvalidInput(field, path, truncated + "shorter than its program headers");
  for (unsigned k = 0; k < h.e_phnum; ++k) {
    Elf64_Phdr p{};
    std::memcpy(&p, bytes.data() + h.e_phoff + k * sizeof p, sizeof p);
    if (p.p_type == PT_LOAD && !inside(p.p_offset, p.p_filesz, bytes.size()))
      throw InvalidInput(field, path, truncated + "its segments need " + std::to_string(p.p_offset + p.p_filesz));
  }
  if (h.e_shentsize != sizeof(Elf64_Shdr) || h.e_shnum == 0 ||
      !inside(h.e_shoff, std::uint64_t{h.e_shnum} * sizeof(Elf64_Shdr), bytes.size()))
    throw InvalidInput(field, path, truncated + "shorter than its section headers, or it has none");
}

Elf64_Shdr section(const std::string& bytes, const Elf64_Ehdr& h, unsigned k) {
  Elf64_Shdr s{};
  std::memcpy(&s, bytes.data() + h.e_shoff + std::uint64_t{k} * sizeof s, sizeof s);
  return s;
}

// The dynamic symbols of law_abi.h's names: their type (STT_*), for those the file defines.
std::map<std::string, unsigned> defined_law_symbols(const std::string& bytes, const Elf64_Ehdr& h,
                                                    const std::string& path, const std::string& field) {
  std::map<std::string, unsigned> found;
  for (unsigned k = 0; k < h.e_shnum; ++k) {
    const Elf64_Shdr symbols = section(bytes, h, k);
    if (symbols.sh_type != SHT_DYNSYM) continue;
    if (symbols.sh_link >= h.e_shnum) throw InvalidInput(field, path, "has a malformed dynamic symbol table");
    const Elf64_Shdr names = section(bytes, h, symbols.sh_link);
    if (!inside(symbols.sh_offset, symbols.sh_size, bytes.size()) ||
        !inside(names.sh_offset, names.sh_size, bytes.size()))
      throw InvalidInput(field, path, "is truncated: its dynamic symbols lie past its end");
    for (std::uint64_t at = 0; at + sizeof(Elf64_Sym) <= symbols.sh_size; at += sizeof(Elf64_Sym)) {
      Elf64_Sym s{};
      std::memcpy(&s, bytes.data() + symbols.sh_offset + at, sizeof s);
      if (s.st_shndx == SHN_UNDEF || s.st_name >= names.sh_size) continue;
      const char* name = bytes.data() + names.sh_offset + s.st_name;
      const std::string_view view(name, strnlen(name, names.sh_size - s.st_name));
      if (view.rfind("mintime_", 0) == 0) found[std::string(view)] = ELF64_ST_TYPE(s.st_info);
    }
  }
  return found;
}

}  // namespace

LawFileSymbols check_law_file(const std::string& path, const std::string& field) {
  const std::string bytes = read_law_file(path, field);
  const Elf64_Ehdr h = checked_header(bytes, path, field);
  require_whole(bytes, h, path, field);
  const std::map<std::string, unsigned> symbols = defined_law_symbols(bytes, h, path, field);
  const auto function = [&](const char* name) {
    const auto it = symbols.find(name);
    if (it == symbols.end()) return false;
    if (it->second != STT_FUNC && it->second != STT_GNU_IFUNC)
      throw InvalidInput(field, path, std::string("defines ") + name + " as data, not as a function");
    return true;
  };
  if (!function("mintime_law")) throw InvalidInput(field, path, "does not define mintime_law");
  const LawFileSymbols found{function("mintime_law_create"), function("mintime_law_destroy"),
                             function("mintime_time_to_go")};
  if (found.create != found.destroy)
    throw InvalidInput(field, path, found.create ? "defines mintime_law_create without mintime_law_destroy"
                                                 : "defines mintime_law_destroy without mintime_law_create");
  return found;
}

}  // namespace mintime
