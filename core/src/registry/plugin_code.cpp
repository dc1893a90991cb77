#include "registry/plugin_code.h"

#include <elf.h>
#include <link.h>

#include <filesystem>
#include <vector>

#include "irl/hash.h"

namespace irl {

namespace {

namespace fs = std::filesystem;

struct Search {
  fs::path plugin;                  // in: the plugin's file, canonical
  std::vector<std::string> needed;  // out: its DT_NEEDED names
  std::vector<std::pair<std::string, fs::path>> loaded;  // out: every loaded object by file name
};

int visit(dl_phdr_info* info, std::size_t, void* data) {
  auto& s = *static_cast<Search*>(data);
  if (info->dlpi_name == nullptr || info->dlpi_name[0] == '\0') return 0;
  std::error_code ec;
  const fs::path file = fs::weakly_canonical(info->dlpi_name, ec);
  s.loaded.emplace_back(file.filename().string(), file);
  if (ec || file != s.plugin) return 0;
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    if (info->dlpi_phdr[i].p_type != PT_DYNAMIC) continue;
    const auto* dyn = reinterpret_cast<const ElfW(Dyn)*>(info->dlpi_addr + info->dlpi_phdr[i].p_vaddr);
    const char* strtab = nullptr;  // relocated by the loader, as glibc does for DT_STRTAB
    for (const auto* d = dyn; d->d_tag != DT_NULL; ++d)
      if (d->d_tag == DT_STRTAB) strtab = reinterpret_cast<const char*>(d->d_un.d_ptr);
    if (strtab == nullptr) return 0;
    for (const auto* d = dyn; d->d_tag != DT_NULL; ++d)
      if (d->d_tag == DT_NEEDED) s.needed.emplace_back(strtab + d->d_un.d_val);
  }
  return 0;
}

}  // namespace

std::string plugin_code_hash(const PluginEntry& entry) {
  std::string out = file_hash(entry.file);
  Search s;
  std::error_code ec;
  s.plugin = fs::weakly_canonical(entry.file, ec);
  dl_iterate_phdr(visit, &s);
  for (const auto& name : s.needed) {
    // libirl_core.so is the host itself, which every plugin needs: not the plugin's code.
    if (name.rfind("libirl_", 0) != 0 || name == "libirl_core.so") continue;
    for (const auto& [loaded, file] : s.loaded)
      if (loaded == name) {
        out += "+" + file_hash(file);
        break;
      }
  }
  return out;
}

}  // namespace irl
