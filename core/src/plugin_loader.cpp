#include "quicksand/plugin_loader.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <boost/dll/shared_library.hpp>
#include <elf.h>

#include <cstring>
#include <fstream>
#include <vector>

#include "quicksand/errors.hpp"
#include "quicksand/plugin_descriptor.hpp"
#include "quicksand/registrar.hpp"

namespace quicksand {

namespace fs = std::filesystem;

namespace {

constexpr const char* core_build_tag = QUICKSAND_BUILD_TAG;
constexpr const char* rebuild_hint =
    "rebuild the plugin against this Quicksand: find_package(Quicksand) with "
    "CMAKE_PREFIX_PATH set to its install prefix, then quicksand_add_plugin()";

// dlopen() maps a library's segments as its headers say: a truncated file (or any file whose
// headers point past its end) then dies of SIGBUS on first touch, inside dlopen, for every
// command. So the ELF header, the program and section header tables and every segment are
// checked to lie inside the file first.
[[noreturn]] void not_a_library(const fs::path& file, const std::string& why) {
  throw PluginError(fmt::format("{} is not a loadable plugin library: {}\n  rebuild it, or remove it from the plugin folder",
                                file.string(), why));
}

#if defined(__aarch64__)
constexpr std::uint16_t host_machine = EM_AARCH64;
constexpr const char* host_name = "aarch64";
#else
constexpr std::uint16_t host_machine = EM_X86_64;
constexpr const char* host_name = "x86-64";
#endif

bool inside(std::uint64_t offset, std::uint64_t length, std::uint64_t size) {
  return offset <= size && length <= size - offset;
}

void check_elf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) not_a_library(file, "it cannot be opened");
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::uint64_t>(in.tellg());
  in.seekg(0);
  Elf64_Ehdr h{};
  if (size < sizeof h || !in.read(reinterpret_cast<char*>(&h), sizeof h))
    not_a_library(file, fmt::format("it is {} bytes long, shorter than an ELF header", size));
  if (std::memcmp(h.e_ident, ELFMAG, SELFMAG) != 0) not_a_library(file, "it is not an ELF file");
  if (h.e_ident[EI_CLASS] != ELFCLASS64 || h.e_ident[EI_DATA] != ELFDATA2LSB || h.e_machine != host_machine)
    not_a_library(file, fmt::format("it is not a 64-bit little-endian {} ELF file", host_name));
  if (h.e_type != ET_DYN) not_a_library(file, "it is not a shared library (ELF type is not ET_DYN)");
  if (h.e_phentsize != sizeof(Elf64_Phdr) || h.e_phnum == 0 ||
      !inside(h.e_phoff, std::uint64_t{h.e_phnum} * sizeof(Elf64_Phdr), size))
    not_a_library(file, fmt::format("its program headers lie outside its {} bytes (truncated?)", size));
  if (h.e_shnum != 0 && (h.e_shentsize != sizeof(Elf64_Shdr) ||
                         !inside(h.e_shoff, std::uint64_t{h.e_shnum} * sizeof(Elf64_Shdr), size)))
    not_a_library(file, fmt::format("its section headers lie outside its {} bytes (truncated?)", size));
  std::vector<Elf64_Phdr> segments(h.e_phnum);
  in.seekg(static_cast<std::streamoff>(h.e_phoff));
  if (!in.read(reinterpret_cast<char*>(segments.data()), static_cast<std::streamsize>(segments.size() * sizeof(Elf64_Phdr))))
    not_a_library(file, "its program headers cannot be read");
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const auto& seg = segments[k];
    if ((seg.p_type == PT_LOAD || seg.p_type == PT_DYNAMIC) && !inside(seg.p_offset, seg.p_filesz, size))
      not_a_library(file, fmt::format("its segment {} (bytes {} to {}) lies outside its {} bytes (truncated?)", k,
                                      seg.p_offset, seg.p_offset + seg.p_filesz, size));
  }
}

std::shared_ptr<boost::dll::shared_library> open_library(const fs::path& file) {
  check_elf(file);
  try {
    return std::make_shared<boost::dll::shared_library>(
        file.string(), boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    throw PluginError(fmt::format("cannot load plugin library {}\n  {}", file.string(), e.what()));
  }
}

const PluginDescriptor& read_descriptor(const boost::dll::shared_library& lib, const fs::path& file) {
  if (!lib.has("quicksand_plugin"))
    throw PluginError(fmt::format(
        "{} is not a Quicksand plugin: it exports no \"quicksand_plugin\" descriptor\n"
        "  export one with QUICKSAND_EXPORT_PLUGIN(descriptor) (see docs/plugins.md)",
        file.string()));
  const auto& d = lib.get_alias<const PluginDescriptor>("quicksand_plugin");
  if (d.abi_version != QUICKSAND_ABI_VERSION)
    throw PluginError(fmt::format(
        "plugin library {} was built for plugin ABI version {}; this quicksand has ABI version {}\n"
        "  {}",
        file.string(), d.abi_version, QUICKSAND_ABI_VERSION, rebuild_hint));
  if (std::strcmp(d.build_tag, core_build_tag) != 0)
    throw PluginError(fmt::format(
        "plugin library {} was built as \"{}\"; this quicksand was built as \"{}\"\n"
        "  the compiler, standard library, C++ standard, scalar type and -march must match\n  {}",
        file.string(), d.build_tag, core_build_tag, rebuild_hint));
  return d;
}

// The naming rule of a plugin folder: it loads the files named libquicksand_<name>.so.
constexpr const char* naming_rule = "a plugin folder loads only files named libquicksand_<name>.so";

bool is_plugin_file(const fs::path& p) {
  const auto name = p.filename().string();
  return name.starts_with("libquicksand_") && p.extension() == ".so";
}

// A shared library (name.so, name.so.1) that the naming rule leaves out: it is reported, since
// it is most likely a plugin that was renamed or built with another name.
bool is_other_library(const fs::path& p) {
  const auto name = p.filename().string();
  return !is_plugin_file(p) && (p.extension() == ".so" || name.find(".so.") != std::string::npos);
}

}  // namespace

void PluginLoader::load_file(const fs::path& library) {
  std::error_code ec;
  const fs::path file = fs::weakly_canonical(library, ec);
  if (!fs::is_regular_file(file))
    throw PluginError(fmt::format("plugin library {} does not exist\n  looked for {}", library.string(),
                                  fs::absolute(library).lexically_normal().string()));
  for (const auto& p : plugins_)
    if (p->library_path == file.string()) return;  // the same file found twice: loaded once

  auto lib = open_library(file);
  const PluginDescriptor& d = read_descriptor(*lib, file);
  for (const auto& p : plugins_) {
    if (p->name == d.name) {
      spdlog::warn("plugin \"{}\" at {} is not loaded: it is shadowed by the copy loaded first, from {} "
                   "(a case's \"plugins\" come first, then the plugin folders in search order; rename a copied plugin)",
                   d.name, file.string(), p->library_path);
      return;
    }
  }
  auto info = std::make_shared<const PluginInfo>(
      PluginInfo{d.name, d.version, file.string(), d.build_tag});
  Registrar registrar(info, lib);
  d.register_into(registrar);
  registry_.add_all(registrar.take());
  plugins_.push_back(info);
  spdlog::debug("loaded plugin \"{}\" {} from {}", info->name, info->version, info->library_path);
}

void PluginLoader::load_folder(const fs::path& folder) {
  searched_.push_back(folder);
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    if (!entry.is_regular_file()) continue;
    if (is_plugin_file(entry.path()))
      files.push_back(entry.path());
    else if (is_other_library(entry.path()))
      spdlog::warn("{} is not loaded: {}", entry.path().lexically_normal().string(), naming_rule);
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) load_file(f);
}

void PluginLoader::load(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec))
    load_folder(path);
  else
    load_file(path);
}

}  // namespace quicksand
